//! Locating a key path in TOML text, so validation errors can name a line and column.

use toml::de::{DeTable, DeValue};

/// 1-based line and column (in characters) of byte `offset` in `text`.
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = before[line_start..].chars().count() + 1;
    (line, column)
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

/// Line and column of the value at dotted `path` (`a.b[2].c`), or of the deepest part of the
/// path that exists (a table header when the key is missing). `None` if nothing matches or the
/// text does not parse.
pub fn locate(text: &str, path: &str) -> Option<(usize, usize)> {
    let root = DeTable::parse(text).ok()?;
    let mut best: Option<usize> = None;
    let mut table: Option<&DeTable<'_>> = Some(root.get_ref());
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
    best.map(|b| line_column(text, b))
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
        assert_eq!(locate(text, "a"), Some((1, 5)));
        assert_eq!(locate(text, "b.c"), Some((3, 5)));
        assert_eq!(locate(text, "b.list[2]"), Some((5, 3)));
        assert_eq!(locate(text, "b.items[1].x"), Some((9, 5)));
        // A missing key falls back to the deepest part that exists.
        assert_eq!(locate(text, "b.missing").map(|p| p.0), Some(2));
        let root = DeTable::parse(text).unwrap();
        let at = |needle: &str| path_at(root.get_ref(), text.find(needle).unwrap());
        assert_eq!(at("2.5").as_deref(), Some("b.c"));
        assert_eq!(at("3]").as_deref(), Some("b.list[2]"));
        assert_eq!(at("x = 7").as_deref(), Some("b.items[1].x"));
    }
}
