//! Figures of a simulation, as SVG and PNG (plotters, pure-Rust backends, the
//! bundled DejaVu Sans for text): joint displacement, velocity and
//! acceleration (the paper's Figs. 10, 21, 22), per-joint inertial / Coriolis /
//! gravity / total torques (Fig. 23), the total torque of every size on one
//! figure, and the end point's path in three projections.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

static FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// Registers the bundled font once (plotters' ab_glyph renderer has no system fonts).
pub(crate) fn init_fonts() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// One line of a panel.
pub(crate) struct Line {
    pub(crate) label: String,
    pub(crate) xy: Vec<(f64, f64)>,
}

/// One panel: a title, axis labels and lines.
pub(crate) struct Panel {
    pub(crate) title: String,
    pub(crate) x_label: String,
    pub(crate) y_label: String,
    pub(crate) lines: Vec<Line>,
}

const COLORS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

fn bounds(lines: &[Line]) -> ((f64, f64), (f64, f64)) {
    let mut x = (f64::INFINITY, f64::NEG_INFINITY);
    let mut y = (f64::INFINITY, f64::NEG_INFINITY);
    for (a, b) in lines.iter().flat_map(|l| l.xy.iter()) {
        x = (x.0.min(*a), x.1.max(*a));
        y = (y.0.min(*b), y.1.max(*b));
    }
    if !x.0.is_finite() {
        return ((0.0, 1.0), (-1.0, 1.0));
    }
    // A constant series (a fixed point) gets a unit-wide band around its value.
    let pad = if y.1 - y.0 < 1e-12 { 1.0 } else { (y.1 - y.0) * 0.05 };
    // Likewise along x (a path that does not move in y): ticks 1e-9 apart
    // would print as a smear of decimals.
    let xpad = if x.1 - x.0 < 1e-12 { 1.0 } else { 0.0 };
    ((x.0 - xpad, x.1 + xpad), (y.0 - pad, y.1 + pad))
}

/// The largest font size up to `size` at which `text` fits in `area`'s width
/// (with a margin), so a long title on a narrow figure shrinks, never clips.
fn fitted<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, text: &str, size: u32) -> u32 {
    let width = area.dim_in_pixel().0.saturating_sub(16);
    let mut size = size;
    while size > 8 {
        match area.estimate_text_size(text, &("sans-serif", size).into_text_style(area)) {
            Ok((w, _)) if w > width => size -= 1,
            _ => break,
        }
    }
    size
}

/// A tick label for an axis whose ticks are about `step` apart: as many
/// decimals as the step needs, and never `-0` (a tick at −1e-17 is zero).
pub(crate) fn tick(value: f64, step: f64) -> String {
    let decimals = if step > 0.0 && step.is_finite() { (-step.log10().floor()).clamp(0.0, 12.0) as usize } else { 3 };
    let text = format!("{value:.decimals$}");
    if text.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        text.trim_start_matches('-').to_string()
    } else {
        text
    }
}

/// Whether `panel` has a legend: when it has several lines, or one whose
/// label its title does not already say.
fn has_legend(panel: &Panel) -> bool {
    match panel.lines.as_slice() {
        [] => false,
        [one] => !one.label.is_empty() && !panel.title.contains(&one.label),
        _ => true,
    }
}

/// Width \[px\] of the legend strip right of a panel's plot (0: no legend).
fn legend_width(panel: &Panel) -> u32 {
    if has_legend(panel) {
        30 + 7 * panel.lines.iter().map(|l| l.label.chars().count() as u32).max().unwrap_or(0)
    } else {
        0
    }
}

fn draw_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, panel: &Panel) -> Result<(), String> {
    let ((x0, x1), (y0, y1)) = bounds(&panel.lines);
    // The legend sits in its own strip right of the plot, so it never covers a curve.
    let legend = legend_width(panel);
    let (plot, strip) = area.split_horizontally(area.dim_in_pixel().0.saturating_sub(legend));
    let caption = fitted(&plot, &panel.title, 18);
    let mut chart = ChartBuilder::on(&plot)
        .caption(&panel.title, ("sans-serif", caption))
        .margin(8)
        .x_label_area_size(36)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| e.to_string())?;
    let (x_step, y_step) = ((x1 - x0) / 10.0, (y1 - y0) / 10.0);
    chart
        .configure_mesh()
        .x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .x_label_formatter(&|v| tick(*v, x_step))
        .y_label_formatter(&|v| tick(*v, y_step))
        .label_style(("sans-serif", 12))
        .draw()
        .map_err(|e| e.to_string())?;
    for (k, line) in panel.lines.iter().enumerate() {
        let color = COLORS[k % COLORS.len()];
        // Thin long series: sub-pixel segments render as dots in the bitmap backend.
        let stride = line.xy.len().div_ceil(600).max(1);
        let points = line.xy.iter().step_by(stride).chain(line.xy.last()).copied();
        chart.draw_series(LineSeries::new(points, color.stroke_width(1))).map_err(|e| e.to_string())?;
    }
    if legend > 0 {
        let style = ("sans-serif", 12).into_text_style(&strip).pos(Pos::new(HPos::Left, VPos::Center));
        for (k, line) in panel.lines.iter().enumerate() {
            let color = COLORS[k % COLORS.len()];
            let y = 40 + 18 * k as i32;
            strip.draw(&PathElement::new(vec![(2, y), (20, y)], color.stroke_width(2))).map_err(|e| e.to_string())?;
            strip.draw(&Text::new(line.label.as_str(), (24, y), style.clone())).map_err(|e| e.to_string())?;
        }
    }
    Ok(())
}

fn draw_all<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    title: &str,
    panels: &[Panel],
    columns: usize,
) -> Result<(), String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let size = fitted(&root, title, 22);
    let root = root.titled(title, ("sans-serif", size)).map_err(|e| e.to_string())?;
    let rows = panels.len().div_ceil(columns);
    let areas = root.split_evenly((rows, columns));
    for (area, panel) in areas.iter().zip(panels) {
        draw_panel(area, panel)?;
    }
    root.present().map_err(|e| e.to_string())
}

/// Writes `stem.svg` and `stem.png` in `dir` with `panels` on a grid.
pub(crate) fn figure(dir: &Path, stem: &str, title: &str, panels: &[Panel], columns: usize) -> Result<(), String> {
    init_fonts();
    let rows = panels.len().div_ceil(columns) as u32;
    let legend = panels.iter().map(legend_width).max().unwrap_or(0);
    let size = ((460 + legend) * columns as u32, 320 * rows + 40);
    let svg = dir.join(format!("{stem}.svg"));
    let png = dir.join(format!("{stem}.png"));
    // Draw to temporary files, then rename: an error never leaves half a figure.
    let (svg_tmp, png_tmp) = (dir.join(format!(".{stem}.tmp.svg")), dir.join(format!(".{stem}.tmp.png")));
    draw_all(SVGBackend::new(&svg_tmp, size).into_drawing_area(), title, panels, columns)?;
    draw_all(BitMapBackend::new(&png_tmp, size).into_drawing_area(), title, panels, columns)?;
    std::fs::rename(&svg_tmp, &svg).map_err(|e| e.to_string())?;
    std::fs::rename(&png_tmp, &png).map_err(|e| e.to_string())?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::tick;

    #[test]
    fn ticks_never_read_minus_zero() {
        assert_eq!(tick(-1e-17, 0.1), "0.0");
        assert_eq!(tick(-0.0, 1.0), "0");
        assert_eq!(tick(-0.04, 0.1), "0.0");
        assert_eq!(tick(-0.25, 0.05), "-0.25");
        assert_eq!(tick(-0.2, 0.1), "-0.2");
        assert_eq!(tick(3.0, 2.0), "3");
        assert_eq!(tick(1234.7, 200.0), "1235");
    }
}
