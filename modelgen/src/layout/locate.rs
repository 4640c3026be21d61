//! Maps YAML key paths (`chain[2].axis`) to line and column in the source.
//!
//! serde_yaml reports positions only for its own errors; validation errors
//! found later (an undefined name, a zero axis) need the place of the key too.
//! This walks the file's YAML events once with yaml-rust2's marked parser and
//! remembers where every key path starts.
//!
//! The same walk, which sees aliases unexpanded, also finds what serde would
//! not report well or at all: keys repeated in one mapping (serde_yaml keeps
//! the last of two equal parameter names silently) and documents whose aliases
//! expand to more nodes than a limit (an alias bomb, which the deserializer
//! would expand in memory). The expanded size is counted, never built: each
//! anchor remembers its subtree's expanded node count and an alias adds it.
//!
//! The index itself stays small whatever the file: nesting deeper than
//! [`MAX_YAML_DEPTH`] is noted and not walked, keys enter paths cut to
//! [`PATH_KEY_CHARS`] characters, and only the first [`INDEXED_ITEMS`] items of
//! a list are indexed (an error further on is placed at the list).

/// Deepest nesting of YAML collections a layout may have (it needs about 5).
pub(crate) const MAX_YAML_DEPTH: usize = 32;

/// Longest key, in characters, that enters a key path whole.
const PATH_KEY_CHARS: usize = 64;

/// Items of one list that get a place of their own in the index.
const INDEXED_ITEMS: usize = 4096;

use std::collections::HashMap;
use yaml_rust2::parser::{Event, MarkedEventReceiver, Parser};
use yaml_rust2::scanner::Marker;

/// Positions of the key paths of one YAML document; lines and columns from 1.
#[derive(Debug, Default, Clone)]
pub(crate) struct Locations {
    spans: HashMap<String, (usize, usize)>,
    /// The first key repeated within one mapping.
    pub(crate) duplicate: Option<DuplicateKey>,
    /// Where the alias-expanded node count first passed the scan's limit.
    pub(crate) too_large_at: Option<(usize, usize, String)>,
    /// Where the nesting first went deeper than [`MAX_YAML_DEPTH`].
    pub(crate) too_deep_at: Option<(usize, usize, String)>,
}

/// A key written twice in one mapping.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct DuplicateKey {
    /// Path of the mapping holding it (empty for the top level).
    pub(crate) map: String,
    /// The key.
    pub(crate) key: String,
    /// Line of its first occurrence.
    pub(crate) first_line: usize,
    /// Line and column of the second.
    pub(crate) at: (usize, usize),
}

enum Frame {
    Map { path: String, key: Option<String>, keys: HashMap<String, usize> },
    Seq { path: String, next: usize },
}

struct Walker {
    stack: Vec<Frame>,
    spans: HashMap<String, (usize, usize)>,
    duplicate: Option<DuplicateKey>,
    /// Expanded node count so far, and its limit.
    nodes: u64,
    max_nodes: u64,
    too_large_at: Option<(usize, usize, String)>,
    /// Per open collection: its anchor id and the node count at its start.
    open: Vec<(usize, u64)>,
    /// Expanded node count of each anchor's subtree, by anchor id.
    anchors: HashMap<usize, u64>,
    too_deep_at: Option<(usize, usize, String)>,
    /// Collections open below [`MAX_YAML_DEPTH`], which are not walked.
    skipped: usize,
}

/// `key` as it enters a path: cut to [`PATH_KEY_CHARS`] characters.
fn path_key(key: &str) -> &str {
    match key.char_indices().nth(PATH_KEY_CHARS) {
        Some((cut, _)) => &key[..cut],
        None => key,
    }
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
            Some(Frame::Map { path, key: Some(k), .. }) => join(path, path_key(k)),
            Some(Frame::Map { path, key: None, .. }) => path.clone(),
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
        if let Some(Frame::Seq { next, .. }) = self.stack.last() {
            if *next >= INDEXED_ITEMS {
                return;
            }
        }
        self.spans.entry(path).or_insert((mark.line().max(1), mark.col() + 1));
    }

    /// Whether the event at `mark` is inside a part too deep to walk; notes the
    /// first such place. `opens` tells whether the event starts a collection.
    fn too_deep(&mut self, opens: bool, mark: Marker) -> bool {
        if self.skipped > 0 || (opens && self.stack.len() >= MAX_YAML_DEPTH) {
            if self.too_deep_at.is_none() {
                self.too_deep_at = Some((mark.line().max(1), mark.col() + 1, self.value_path()));
            }
            return true;
        }
        false
    }

    /// Counts `n` more expanded nodes, noting where the count passes the limit.
    fn count(&mut self, n: u64, mark: Marker) {
        self.nodes = self.nodes.saturating_add(n);
        if self.nodes > self.max_nodes && self.too_large_at.is_none() {
            self.too_large_at = Some((mark.line().max(1), mark.col() + 1, self.value_path()));
        }
    }
}

impl MarkedEventReceiver for Walker {
    fn on_event(&mut self, event: Event, mark: Marker) {
        let opens = matches!(event, Event::MappingStart(..) | Event::SequenceStart(..));
        let closes = matches!(event, Event::MappingEnd | Event::SequenceEnd);
        if !closes && self.too_deep(opens, mark) {
            // Count it (aliases elsewhere may repeat it) but do not index it.
            self.count(1, mark);
            self.skipped += usize::from(opens);
            return;
        }
        if closes && self.skipped > 0 {
            self.skipped -= 1;
            return;
        }
        match event {
            Event::Scalar(text, _, anchor, _) => {
                self.count(1, mark);
                if anchor > 0 {
                    self.anchors.insert(anchor, 1);
                }
                if let Some(Frame::Map { path, key: key @ None, keys }) = self.stack.last_mut() {
                    // A block mapping's start mark is unreliable: place the
                    // mapping itself at its first key.
                    let (map_path, full) = (path.clone(), join(path, path_key(&text)));
                    let line = mark.line().max(1);
                    match keys.get(&text) {
                        Some(&first_line) if self.duplicate.is_none() => {
                            self.duplicate = Some(DuplicateKey {
                                map: map_path.clone(),
                                key: text.clone(),
                                first_line,
                                at: (line, mark.col() + 1),
                            });
                        }
                        Some(_) => {}
                        None => {
                            keys.insert(text.clone(), line);
                        }
                    }
                    *key = Some(text);
                    self.record(map_path, mark);
                    self.record(full, mark);
                } else {
                    let path = self.value_path();
                    self.record(path, mark);
                    self.after_value();
                }
            }
            Event::Alias(anchor) => {
                // An alias to an anchor still open (a recursive document) counts
                // one node; serde_yaml rejects those itself.
                let size = self.anchors.get(&anchor).copied().unwrap_or(1);
                self.count(size, mark);
                let path = self.value_path();
                self.record(path, mark);
                self.after_value();
            }
            Event::MappingStart(anchor, _) => {
                self.count(1, mark);
                self.open.push((anchor, self.nodes));
                let path = self.value_path();
                self.stack.push(Frame::Map { path, key: None, keys: HashMap::new() });
            }
            Event::SequenceStart(anchor, _) => {
                self.count(1, mark);
                self.open.push((anchor, self.nodes));
                let path = self.value_path();
                self.record(path.clone(), mark);
                self.stack.push(Frame::Seq { path, next: 0 });
            }
            Event::MappingEnd | Event::SequenceEnd => {
                if let Some((anchor, start)) = self.open.pop() {
                    if anchor > 0 {
                        self.anchors.insert(anchor, self.nodes - start + 1);
                    }
                }
                self.stack.pop();
                self.after_value();
            }
            _ => {}
        }
    }
}

impl Locations {
    /// Indexes `text`; a file that does not parse yields the index of the
    /// part before the syntax error. (Used by the exercise reader of the
    /// `cli` feature and by the tests.)
    #[cfg_attr(not(any(feature = "cli", test)), allow(dead_code))]
    pub(crate) fn index(text: &str) -> Self {
        Self::scan(text, usize::MAX)
    }

    /// Indexes `text` and notes where its alias-expanded node count passes `max_nodes`.
    pub(crate) fn scan(text: &str, max_nodes: usize) -> Self {
        let mut walker = Walker {
            stack: Vec::new(),
            spans: HashMap::new(),
            duplicate: None,
            nodes: 0,
            max_nodes: u64::try_from(max_nodes).unwrap_or(u64::MAX),
            too_large_at: None,
            open: Vec::new(),
            anchors: HashMap::new(),
            too_deep_at: None,
            skipped: 0,
        };
        if let Err(e) = Parser::new_from_str(text).load(&mut walker, false) {
            // The scanner has a nesting limit of its own, which it may reach
            // before the walk does (it reads flow collections ahead).
            if e.info().contains("recursion limit") && walker.too_deep_at.is_none() {
                let mark = e.marker();
                walker.too_deep_at = Some((mark.line().max(1), mark.col() + 1, walker.value_path()));
            }
        }
        Locations {
            spans: walker.spans,
            duplicate: walker.duplicate,
            too_large_at: walker.too_large_at,
            too_deep_at: walker.too_deep_at,
        }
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
        assert_eq!(at.duplicate, None);
    }

    #[test]
    fn finds_the_first_repeated_key() {
        let at = Locations::index("name: x\nparameters:\n  l: 1\n  m: 2\n  l: 3\nname: y\n");
        let d = at.duplicate.unwrap();
        assert_eq!((d.map.as_str(), d.key.as_str(), d.first_line, d.at), ("parameters", "l", 3, (5, 3)));
    }

    #[test]
    fn counts_aliases_expanded_without_expanding_them() {
        // 10 levels of 10 aliases each: 10^10 nodes once expanded.
        let mut text = String::from("a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n");
        for level in 1..10 {
            let refs = vec![format!("*a{}", level - 1); 10].join(", ");
            text += &format!("a{level}: &a{level} [{refs}]\n");
        }
        let at = Locations::scan(&text, 1_000_000);
        let (line, _, path) = at.too_large_at.expect("over the limit");
        assert!((6..=8).contains(&line), "line {line}");
        assert!(path.starts_with('a'), "{path}");
        assert!(Locations::scan("a: &a [1, 2]\nb: [*a, *a]\n", 13).too_large_at.is_none());
        assert!(Locations::scan("a: &a [1, 2]\nb: [*a, *a]\n", 12).too_large_at.is_some());
    }

    #[test]
    fn stays_small_on_deep_nesting_and_long_keys() {
        let deep = format!("a: {}{}\n", "[".repeat(200_000), "]".repeat(200_000));
        let at = Locations::index(&deep);
        let (line, _, path) = at.too_deep_at.expect("too deep");
        assert_eq!(line, 1);
        assert!(path.starts_with('a'), "{path}");
        assert!(at.spans.len() <= MAX_YAML_DEPTH + 1);
        // Block nesting, which the scanner does not limit.
        let block: String = (0..40).map(|i| format!("{}k{i}:\n", " ".repeat(i))).collect();
        let (line, _, _) = Locations::index(&block).too_deep_at.expect("too deep");
        assert_eq!(line, MAX_YAML_DEPTH + 1);
        let long = format!("{}: [{}]\n", "k".repeat(1000), vec!["1"; 10_000].join(", "));
        let at = Locations::index(&long);
        assert!(at.spans.len() <= INDEXED_ITEMS + 2, "{}", at.spans.len());
        assert!(at.spans.keys().all(|p| p.len() < 100), "paths stay short");
        assert_eq!(at.find(&format!("{}[3]", "k".repeat(PATH_KEY_CHARS))), (1, 1013));
    }
}
