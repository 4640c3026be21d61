//! Reading a measurement CSV: a header row, then one row per sample.
//!
//! Columns (any order): `t` \[s\], and per coordinate `c` of the layout
//! (`coordinates` order does not matter): `q_c` \[rad or m\] and `tau_c`
//! \[N·m or N\], optionally `qd_c` and `qdd_c`. Samples must be equally spaced
//! in time (within 1 % of the median step): the filter of [`super::filter`]
//! assumes one sampling rate.

use super::error::{DataError, Place};
use std::path::Path;

/// Relative deviation of a time step from the median step that is accepted.
const STEP_TOLERANCE: f64 = 0.01;

/// Measured samples, one column per signal (see the module docs).
#[derive(Debug, Clone)]
pub struct Measurements {
    /// The file as the user named it.
    pub file: String,
    /// Time of each sample \[s\].
    pub t: Vec<f64>,
    /// `q[c][k]`: coordinate `c` at sample `k`.
    pub q: Vec<Vec<f64>>,
    /// Measured rates, where the file has a `qd_c` column.
    pub qd: Vec<Option<Vec<f64>>>,
    /// Measured accelerations, where the file has a `qdd_c` column.
    pub qdd: Vec<Option<Vec<f64>>>,
    /// Measured joint torques (or forces).
    pub tau: Vec<Vec<f64>>,
}

impl Measurements {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// True without samples.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The sampling period \[s\] (the median step).
    pub fn step(&self) -> f64 {
        median_step(&self.t)
    }
}

fn median_step(t: &[f64]) -> f64 {
    let mut steps: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    if steps.is_empty() {
        return 0.0;
    }
    let mid = steps.len() / 2;
    *steps.select_nth_unstable_by(mid, f64::total_cmp).1
}

/// What one CSV column holds.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Column {
    Time,
    Q(usize),
    Qd(usize),
    Qdd(usize),
    Tau(usize),
}

/// Reads `path` (named `shown` in errors) for a model with `coordinates`,
/// needing at least `min_samples` rows.
pub fn read(
    path: &Path,
    shown: &str,
    coordinates: &[String],
    min_samples: usize,
    max_bytes: u64,
) -> Result<Measurements, DataError> {
    let file = shown.to_string();
    let io = |source| DataError::Read { file: file.clone(), source };
    let size = std::fs::metadata(path).map_err(io)?.len();
    if size > max_bytes {
        return Err(DataError::TooLarge { file, bytes: size, limit: max_bytes });
    }
    let text = std::fs::read(path).map_err(io)?;
    parse(&text, shown, coordinates, min_samples)
}

/// [`read`] from bytes already in memory.
pub fn parse(text: &[u8], shown: &str, coordinates: &[String], min_samples: usize) -> Result<Measurements, DataError> {
    let file = shown.to_string();
    let mut reader = csv::ReaderBuilder::new().has_headers(true).flexible(true).trim(csv::Trim::All).from_reader(text);
    let place = |line: u64, column: usize| Place { file: file.clone(), line, column };
    let headers = reader.headers().map_err(|e| csv_error(&file, &e))?.clone();
    let columns = header_columns(&headers, coordinates, &place)?;
    let n = coordinates.len();
    let mut m = Measurements {
        file: file.clone(),
        t: Vec::new(),
        q: vec![Vec::new(); n],
        qd: (0..n).map(|c| columns.contains(&Column::Qd(c)).then(Vec::new)).collect(),
        qdd: (0..n).map(|c| columns.contains(&Column::Qdd(c)).then(Vec::new)).collect(),
        tau: vec![Vec::new(); n],
    };
    let mut record = csv::StringRecord::new();
    let mut previous: Option<(f64, u64)> = None;
    let mut lines = Vec::new();
    loop {
        match reader.read_record(&mut record) {
            Ok(false) => break,
            Ok(true) => {}
            Err(e) => return Err(csv_error(&file, &e)),
        }
        let line = record.position().map_or(0, |p| p.line());
        lines.push(line);
        if record.len() != columns.len() {
            return Err(DataError::RowLength { at: place(line, 1), found: record.len(), expected: columns.len() });
        }
        for (k, (cell, &column)) in record.iter().zip(&columns).enumerate() {
            let name = &headers[k];
            let value: f64 = cell.parse().map_err(|_| DataError::NotANumber {
                at: place(line, k + 1),
                name: name.to_string(),
                text: cell.chars().take(40).collect(),
            })?;
            if !value.is_finite() {
                return Err(DataError::NonFinite { at: place(line, k + 1), name: name.to_string(), value });
            }
            match column {
                Column::Time => {
                    if let Some((t0, line0)) = previous {
                        if value <= t0 {
                            return Err(DataError::TimeNotIncreasing {
                                at: place(line, k + 1),
                                value,
                                previous: t0,
                                previous_line: line0,
                            });
                        }
                    }
                    previous = Some((value, line));
                    m.t.push(value);
                }
                Column::Q(c) => m.q[c].push(value),
                Column::Qd(c) => m.qd[c].as_mut().expect("a qd column").push(value),
                Column::Qdd(c) => m.qdd[c].as_mut().expect("a qdd column").push(value),
                Column::Tau(c) => m.tau[c].push(value),
            }
        }
    }
    if m.len() < min_samples {
        return Err(DataError::TooFewSamples { file, found: m.len(), needed: min_samples });
    }
    check_steps(&m, &lines)?;
    Ok(m)
}

fn check_steps(m: &Measurements, lines: &[u64]) -> Result<(), DataError> {
    let step = m.step();
    for (k, w) in m.t.windows(2).enumerate() {
        let dt = w[1] - w[0];
        if (dt - step).abs() > STEP_TOLERANCE * step {
            let line = lines.get(k + 1).copied().unwrap_or(0);
            return Err(DataError::UnevenSampling {
                at: Place { file: m.file.clone(), line, column: 1 },
                step: dt,
                median: step,
            });
        }
    }
    Ok(())
}

fn header_columns(
    headers: &csv::StringRecord,
    coordinates: &[String],
    place: &dyn Fn(u64, usize) -> Place,
) -> Result<Vec<Column>, DataError> {
    let mut known: Vec<(String, Column)> = vec![("t".into(), Column::Time)];
    for (c, name) in coordinates.iter().enumerate() {
        known.push((format!("q_{name}"), Column::Q(c)));
        known.push((format!("qd_{name}"), Column::Qd(c)));
        known.push((format!("qdd_{name}"), Column::Qdd(c)));
        known.push((format!("tau_{name}"), Column::Tau(c)));
    }
    let mut columns = Vec::with_capacity(headers.len());
    for (k, name) in headers.iter().enumerate() {
        let Some((_, column)) = known.iter().find(|(n, _)| n == name) else {
            let hint = crate::error::closest(name, known.iter().map(|(n, _)| n.as_str()))
                .map(|s| format!("did you mean `{s}`?"))
                .unwrap_or_else(|| {
                    format!("the columns are `t`, then `q_c`, `tau_c` and optionally `qd_c`, `qdd_c` for each coordinate c of {}", coordinates.join(", "))
                });
            return Err(DataError::UnknownColumn { at: place(1, k + 1), name: name.to_string(), hint });
        };
        if let Some(first) = columns.iter().position(|c| c == column) {
            return Err(DataError::DuplicateColumn { at: place(1, k + 1), name: name.to_string(), first: first + 1 });
        }
        columns.push(*column);
    }
    let mut required = vec!["t".to_string()];
    for name in coordinates {
        required.push(format!("q_{name}"));
        required.push(format!("tau_{name}"));
    }
    for name in required {
        let column = known.iter().find(|(n, _)| *n == name).expect("a known column").1;
        if !columns.contains(&column) {
            return Err(DataError::MissingColumn { at: place(1, 1), name });
        }
    }
    Ok(columns)
}

fn csv_error(file: &str, e: &csv::Error) -> DataError {
    let line = e.position().map_or(0, |p| p.line());
    DataError::Csv { at: Place { file: file.to_string(), line, column: 1 }, message: e.to_string() }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn coords() -> Vec<String> {
        vec!["a".into(), "b".into()]
    }

    fn parse_str(text: &str) -> Result<Measurements, DataError> {
        parse(text.as_bytes(), "m.csv", &coords(), 2)
    }

    #[test]
    fn reads_columns_in_any_order() {
        let m = parse_str("tau_b,t,q_a,q_b,tau_a,qd_a\n1,0,2,3,4,5\n6,0.01,7,8,9,10\n").unwrap();
        assert_eq!(m.t, vec![0.0, 0.01]);
        assert_eq!(m.q, vec![vec![2.0, 7.0], vec![3.0, 8.0]]);
        assert_eq!(m.tau, vec![vec![4.0, 9.0], vec![1.0, 6.0]]);
        assert_eq!(m.qd[0], Some(vec![5.0, 10.0]));
        assert!(m.qd[1].is_none() && m.qdd[0].is_none());
    }

    #[test]
    fn names_the_place_of_each_problem() {
        let cases = [
            ("t,q_a,q_b,tau_a,tau_x\n", "m.csv:1:5", "did you mean `tau_a`"),
            ("t,q_a,q_b,tau_a\n0,1,2,3\n", "m.csv:1:1", "`tau_b`"),
            ("t,q_a,q_b,tau_a,tau_b\n0,1,2,3,4\n0.01,1,x2,3,4\n", "m.csv:3:3", "`x2`"),
            ("t,q_a,q_b,tau_a,tau_b\n0,1,2,3,4\n0.01,1,NaN,3,4\n", "m.csv:3:3", "NaN"),
            ("t,q_a,q_b,tau_a,tau_b\n0,1,2,3,4\n0,1,2,3,4\n", "m.csv:3:1", "increase"),
            ("t,q_a,q_b,tau_a,tau_b\n0,1,2,3,4\n", "m.csv", "1 sample"),
            (
                "t,q_a,q_b,tau_a,tau_b\n0,1,2,3,4\n0.01,1,2,3,4\n0.02,1,2,3,4\n0.03,1,2,3,4\n0.08,1,2,3,4\n",
                "m.csv:6:1",
                "step",
            ),
            ("t,q_a,q_a,tau_a,tau_b\n", "m.csv:1:3", "duplicate"),
        ];
        for (text, place, words) in cases {
            let e = parse_str(text).expect_err(text).to_string();
            assert!(e.starts_with(place), "{text}: {e}");
            assert!(e.contains(words), "{text}: {e}");
        }
    }
}
