//! Where a generation's time goes: wall-clock times of its stages, for
//! `modelgen emit --timings` (printed to standard error) and
//! [`Request::code_with_timings`](crate::Request::code_with_timings).
//!
//! Stages are recorded in the order they ran, with a dotted name for a part
//! of a stage (`model.dynamics` is part of `model`). Where a stage runs on
//! two threads (the module is written unit by unit by two threads, see
//! [`emit_file`](crate::emit::emit_file)), its parts are recorded per thread
//! (`write.thread1.format`), so the parts' times add up to more than the
//! stage's wall time. Measuring costs two `Instant::now()` per stage, and
//! nothing is recorded when no one asks ([`Timings::off`]), so the stages
//! need no second code path.

use std::fmt;
use std::time::{Duration, Instant};

/// Stage times of one generation, in the order the stages ran.
#[derive(Debug, Clone, Default)]
pub struct Timings {
    enabled: bool,
    stages: Vec<(String, Duration)>,
}

impl Timings {
    /// A recorder that records.
    pub fn new() -> Timings {
        Timings { enabled: true, stages: Vec::new() }
    }

    /// A recorder that records nothing (what the untimed entry points pass).
    pub fn off() -> Timings {
        Timings { enabled: false, stages: Vec::new() }
    }

    /// Runs `f`, recording its wall time as stage `name`.
    pub fn time<T>(&mut self, name: &str, f: impl FnOnce() -> T) -> T {
        if !self.enabled {
            return f();
        }
        let start = Instant::now();
        let out = f();
        self.record(name, start.elapsed());
        out
    }

    /// Records `elapsed` as stage `name` (for a time measured elsewhere,
    /// e.g. on another thread).
    pub fn record(&mut self, name: &str, elapsed: Duration) {
        if self.enabled {
            self.stages.push((name.to_string(), elapsed));
        }
    }

    /// The recorded stages, `(name, wall time)`, in the order they ran.
    pub fn stages(&self) -> &[(String, Duration)] {
        &self.stages
    }

    /// The time of stage `name`, if it was recorded.
    pub fn get(&self, name: &str) -> Option<Duration> {
        self.stages.iter().find(|(n, _)| n == name).map(|&(_, d)| d)
    }
}

/// One stage a line, `name  milliseconds`, parts indented under their stage.
impl fmt::Display for Timings {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let width = self.stages.iter().map(|(n, _)| n.len()).max().unwrap_or(0);
        for (name, elapsed) in &self.stages {
            let depth = name.matches('.').count();
            let indent = "  ".repeat(depth);
            let pad = width.saturating_sub(name.len()) + 2;
            writeln!(f, "{indent}{name}{:pad$}{:>9.2} ms", "", elapsed.as_secs_f64() * 1e3)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn records_in_order_and_only_when_on() {
        let mut t = Timings::new();
        let x = t.time("model", || 2 + 2);
        t.record("model.part", Duration::from_millis(3));
        assert_eq!(x, 4);
        let names: Vec<&str> = t.stages().iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["model", "model.part"]);
        assert_eq!(t.get("model.part"), Some(Duration::from_millis(3)));
        let text = t.to_string();
        assert!(text.lines().nth(1).is_some_and(|l| l.starts_with("  model.part") && l.ends_with("3.00 ms")), "{text}");
        let mut off = Timings::off();
        assert_eq!(off.time("model", || 5), 5);
        off.record("x", Duration::from_millis(1));
        assert!(off.stages().is_empty());
    }
}
