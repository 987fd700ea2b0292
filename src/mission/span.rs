//! Locating a key path in TOML text, so validation errors can name a line and column.

use toml::de::{DeTable, DeValue};

/// 1-based line and column (in characters) of byte `offset` in `text` (one look-up; for many,
/// build a [`Locator`]).
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    Lines::new(text).line_column(text, offset)
}

/// The start of every line of a text, so that the line and column of an offset cost a binary
/// search instead of a scan from the start (a file with thousands of problems is located in
/// linear time, issue 12).
#[derive(Debug)]
struct Lines {
    /// Byte offset of the start of each line.
    starts: Vec<usize>,
    /// Whether each line is ASCII (its column is then its byte offset).
    ascii: Vec<bool>,
}

impl Lines {
    fn new(text: &str) -> Self {
        let mut starts = vec![0];
        let mut ascii = Vec::new();
        let mut line_ascii = true;
        for (i, b) in text.bytes().enumerate() {
            line_ascii &= b.is_ascii();
            if b == b'\n' {
                starts.push(i + 1);
                ascii.push(line_ascii);
                line_ascii = true;
            }
        }
        ascii.push(line_ascii);
        Self { starts, ascii }
    }

    fn line_column(&self, text: &str, offset: usize) -> (usize, usize) {
        let mut offset = offset.min(text.len());
        while !text.is_char_boundary(offset) {
            offset -= 1;
        }
        let line = self.starts.partition_point(|&s| s <= offset);
        let start = self.starts[line - 1];
        let column = if self.ascii[line - 1] {
            offset - start
        } else {
            text[start..offset].chars().count()
        };
        (line, column + 1)
    }
}

/// Finds key paths in one text, parsing it once (on first use) however many problems it has.
#[derive(Debug)]
pub struct Locator<'t> {
    text: &'t str,
    lines: Lines,
    root: std::cell::OnceCell<Option<toml::Spanned<DeTable<'t>>>>,
}

impl<'t> Locator<'t> {
    /// A locator of `text` (nothing is parsed yet).
    pub fn new(text: &'t str) -> Self {
        Self {
            text,
            lines: Lines::new(text),
            root: std::cell::OnceCell::new(),
        }
    }

    /// 1-based line and column of byte `offset`.
    pub fn line_column(&self, offset: usize) -> (usize, usize) {
        self.lines.line_column(self.text, offset)
    }

    /// Line and column of the value at dotted `path` (`a.b[2].c`), or of the deepest part of
    /// the path that exists (a table header when the key is missing). `None` if nothing
    /// matches or the text does not parse.
    pub fn locate(&self, path: &str) -> Option<(usize, usize)> {
        let root = self
            .root
            .get_or_init(|| DeTable::parse(self.text).ok())
            .as_ref()?;
        offset_of(root.get_ref(), path).map(|o| self.line_column(o))
    }
}

/// One step of a key path.
enum Step<'a> {
    Key(&'a str),
    Index(usize),
}

fn steps(path: &str) -> Vec<Step<'_>> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (name, rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if !name.is_empty() {
            out.push(Step::Key(name));
        }
        for idx in rest.split('[').filter(|s| !s.is_empty()) {
            if let Ok(i) = idx.trim_end_matches(']').parse() {
                out.push(Step::Index(i));
            }
        }
    }
    out
}

/// Byte offset of the value at dotted `path` (`a.b[2].c`) in a parsed document, or of the
/// deepest part of the path that exists. `None` if nothing matches.
pub fn offset_of(root: &DeTable<'_>, path: &str) -> Option<usize> {
    let mut best: Option<usize> = None;
    let mut table: Option<&DeTable<'_>> = Some(root);
    let mut value: Option<&DeValue<'_>> = None;
    for step in steps(path) {
        let next = match (step, table, value) {
            (Step::Key(k), Some(t), _) => t
                .iter()
                .find(|(key, _)| key.get_ref().as_ref() == k)
                .map(|(key, v)| (key.span().start, v)),
            (Step::Index(i), _, Some(DeValue::Array(a))) => a.get(i).map(|v| (v.span().start, v)),
            _ => None,
        };
        let Some((key_start, v)) = next else { break };
        // Point at the value where it has a position of its own, else at the key.
        let start = if v.span().end > v.span().start {
            v.span().start
        } else {
            key_start
        };
        best = Some(start);
        value = Some(v.get_ref());
        table = match v.get_ref() {
            DeValue::Table(t) => Some(t),
            _ => None,
        };
    }
    best
}

/// The dotted key path (`a.b[2].c`) at byte `offset`: the deepest key whose name or value
/// covers it. `None` outside every key.
pub fn path_at(table: &DeTable<'_>, offset: usize) -> Option<String> {
    let covers = |s: std::ops::Range<usize>| s.start <= offset && offset < s.end.max(s.start + 1);
    fn within(value: &DeValue<'_>, offset: usize, path: String) -> Option<String> {
        match value {
            DeValue::Table(t) => path_at(t, offset).map(|p| format!("{path}.{p}")),
            DeValue::Array(a) => a.iter().enumerate().find_map(|(i, v)| {
                let item = format!("{path}[{i}]");
                within(v.get_ref(), offset, item.clone()).or_else(|| {
                    let s = v.span();
                    (s.start <= offset && offset < s.end).then_some(item)
                })
            }),
            _ => None,
        }
    }
    table.iter().find_map(|(key, value)| {
        let name = key.get_ref().to_string();
        within(value.get_ref(), offset, name.clone())
            .or_else(|| (covers(key.span()) || covers(value.span())).then_some(name))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_nested_keys_and_array_items() {
        let text =
            "a = 1\n[b]\nc = 2.5\nlist = [1, 2,\n  3]\n[[b.items]]\nx = 1\n[[b.items]]\nx = 7\n";
        let l = Locator::new(text);
        let locate = |p: &str| l.locate(p);
        assert_eq!(locate("a"), Some((1, 5)));
        assert_eq!(locate("b.c"), Some((3, 5)));
        assert_eq!(locate("b.list[2]"), Some((5, 3)));
        assert_eq!(locate("b.items[1].x"), Some((9, 5)));
        // A missing key falls back to the deepest part that exists.
        assert_eq!(locate("b.missing").map(|p| p.0), Some(2));
        assert_eq!(line_column("ab\ncé\u{e9}d", 8), (2, 4));
        assert_eq!(l.line_column(text.len() + 5).0, 10);
        let root = DeTable::parse(text).unwrap();
        let at = |needle: &str| path_at(root.get_ref(), text.find(needle).unwrap());
        assert_eq!(at("2.5").as_deref(), Some("b.c"));
        assert_eq!(at("3]").as_deref(), Some("b.list[2]"));
        assert_eq!(at("x = 7").as_deref(), Some("b.items[1].x"));
    }
}
