//! Figures of a simulation, as SVG and PNG (plotters, pure-Rust backends, the
//! bundled DejaVu Sans for text): joint displacement, velocity and
//! acceleration (the paper's Figs. 10, 21, 22), per-joint inertial / Coriolis /
//! gravity / total torques (Fig. 23), the total torque of every size on one
//! figure, and the end point's path in three projections.

use plotters::coord::Shift;
use plotters::prelude::*;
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
    let xpad = if x.1 > x.0 { 0.0 } else { 1e-9 };
    ((x.0 - xpad, x.1 + xpad), (y.0 - pad, y.1 + pad))
}

fn draw_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, panel: &Panel) -> Result<(), String> {
    let ((x0, x1), (y0, y1)) = bounds(&panel.lines);
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 18))
        .margin(8)
        .x_label_area_size(36)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .label_style(("sans-serif", 12))
        .draw()
        .map_err(|e| e.to_string())?;
    for (k, line) in panel.lines.iter().enumerate() {
        let color = COLORS[k % COLORS.len()];
        // Thin long series: sub-pixel segments render as dots in the bitmap backend.
        let stride = line.xy.len().div_ceil(600).max(1);
        let points = line.xy.iter().step_by(stride).chain(line.xy.last()).copied();
        chart
            .draw_series(LineSeries::new(points, color.stroke_width(1)))
            .map_err(|e| e.to_string())?
            .label(line.label.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
    }
    if panel.lines.len() > 1 {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 12))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| e.to_string())?;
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
    let root = root.titled(title, ("sans-serif", 22)).map_err(|e| e.to_string())?;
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
    let size = (460 * columns as u32, 320 * rows + 40);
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
