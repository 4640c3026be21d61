//! Maps YAML key paths (`chain[2].axis`) to line and column in the source.
//!
//! serde_yaml reports positions only for its own errors; validation errors
//! found later (an undefined name, a zero axis) need the place of the key too.
//! This walks the file's YAML events once with yaml-rust2's marked parser and
//! remembers where every key path starts.

use std::collections::HashMap;
use yaml_rust2::parser::{Event, MarkedEventReceiver, Parser};
use yaml_rust2::scanner::Marker;

/// Positions of the key paths of one YAML document; lines and columns from 1.
#[derive(Debug, Default, Clone)]
pub(crate) struct Locations {
    spans: HashMap<String, (usize, usize)>,
}

enum Frame {
    Map { path: String, key: Option<String> },
    Seq { path: String, next: usize },
}

struct Walker {
    stack: Vec<Frame>,
    spans: HashMap<String, (usize, usize)>,
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

impl Walker {
    fn value_path(&self) -> String {
        match self.stack.last() {
            Some(Frame::Map { path, key: Some(k) }) => join(path, k),
            Some(Frame::Map { path, key: None }) => path.clone(),
            Some(Frame::Seq { path, next }) => format!("{path}[{next}]"),
            None => String::new(),
        }
    }

    fn after_value(&mut self) {
        match self.stack.last_mut() {
            Some(Frame::Map { key, .. }) => *key = None,
            Some(Frame::Seq { next, .. }) => *next += 1,
            None => {}
        }
    }

    fn record(&mut self, path: String, mark: Marker) {
        self.spans.entry(path).or_insert((mark.line().max(1), mark.col() + 1));
    }
}

impl MarkedEventReceiver for Walker {
    fn on_event(&mut self, event: Event, mark: Marker) {
        match event {
            Event::Scalar(text, ..) => {
                if let Some(Frame::Map { path, key: key @ None }) = self.stack.last_mut() {
                    // A block mapping's start mark is unreliable: place the
                    // mapping itself at its first key.
                    let (map_path, full) = (path.clone(), join(path, &text));
                    *key = Some(text);
                    self.record(map_path, mark);
                    self.record(full, mark);
                } else {
                    let path = self.value_path();
                    self.record(path, mark);
                    self.after_value();
                }
            }
            Event::Alias(_) => {
                let path = self.value_path();
                self.record(path, mark);
                self.after_value();
            }
            Event::MappingStart(..) => {
                let path = self.value_path();
                self.stack.push(Frame::Map { path, key: None });
            }
            Event::SequenceStart(..) => {
                let path = self.value_path();
                self.record(path.clone(), mark);
                self.stack.push(Frame::Seq { path, next: 0 });
            }
            Event::MappingEnd | Event::SequenceEnd => {
                self.stack.pop();
                self.after_value();
            }
            _ => {}
        }
    }
}

impl Locations {
    /// Indexes `text`; a file that does not parse yields an empty index.
    pub(crate) fn index(text: &str) -> Self {
        let mut walker = Walker { stack: Vec::new(), spans: HashMap::new() };
        let _ = Parser::new_from_str(text).load(&mut walker, false);
        Locations { spans: walker.spans }
    }

    /// Line and column of `path`, or of its nearest enclosing key, or (1, 1).
    pub(crate) fn find(&self, path: &str) -> (usize, usize) {
        let mut p = path.to_string();
        loop {
            if let Some(&at) = self.spans.get(&p) {
                return at;
            }
            match p.rfind(['.', '[']) {
                Some(cut) => p.truncate(cut),
                None => return (1, 1),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_nested_keys_and_items() {
        let text = "name: x\nchain:\n  - module: m\n    axis: -z\n  - module: n\n    axis: [0, 1, 0]\n";
        let at = Locations::index(text);
        assert_eq!(at.find("name"), (1, 1));
        assert_eq!(at.find("chain[1].axis"), (6, 5));
        assert_eq!(at.find("chain[0].module"), (3, 5));
        assert_eq!(at.find("chain[1].axis[2]"), (6, 18));
        assert_eq!(at.find("chain[0].nothing"), (3, 5));
    }
}
