//! The `srocket` command's store of Euler nose-flow nodes between runs: one small text file per
//! node in the cache directory ([`cache_dir`]).
//!
//! A file is named after the node's key (`nose-euler-<fingerprint>-<shape>-k<node>.txt`: the
//! fingerprint is the solver revision and a hash of its options and Mach nodes, so another
//! srocket never reads values computed with other numerics). It holds a comment line, one
//! "mach value" line per Mach node (the shortest representation that reads back to the same
//! f64) and an end line; it is written under a unique temporary name and renamed, so a reader
//! never sees half a file. A file that does not parse (cut short, edited, unreadable) is
//! ignored: the node is solved again and the file rewritten.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use aero::{EulerNoseDrag, NoseFlowKey, NoseFlowNode, NoseFlowStore};

/// Last line of a complete node file (a file cut short anywhere lacks it).
const NODE_FILE_END: &str = "# end";

/// Nose-flow nodes kept as files in one directory (created when first written).
#[derive(Debug, Clone)]
pub struct NoseFlowFiles {
    dir: PathBuf,
}

impl NoseFlowFiles {
    /// A store in `dir`.
    pub fn new(dir: impl Into<PathBuf>) -> Self {
        Self { dir: dir.into() }
    }

    /// The file of the node `key`.
    pub fn path(&self, key: &NoseFlowKey) -> PathBuf {
        self.dir.join(format!("nose-euler-{}.txt", key.id()))
    }
}

impl NoseFlowStore for NoseFlowFiles {
    fn load(&self, key: &NoseFlowKey) -> Option<NoseFlowNode> {
        read_node(&self.path(key))
    }

    /// Best effort: a cache that cannot be written is not an error.
    fn save(&self, key: &NoseFlowKey, node: &NoseFlowNode) {
        let path = self.path(key);
        let mut text = format!(
            "# srocket Euler nose wave drag on the base area: {:?}, fineness {}\n",
            key.shape, key.fineness
        );
        for (mach, v) in node.mach.iter().zip(&node.wave_drag) {
            // shortest representation that reads back to the same f64
            text.push_str(&format!("{mach} {v}\n"));
        }
        text.push_str(NODE_FILE_END);
        text.push('\n');
        // unique per process and moment, so writers sharing the directory (other hosts with the
        // same process id included) never write the same temporary file
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos());
        let tmp = path.with_extension(format!("tmp-{}-{nanos}", std::process::id()));
        let written = std::fs::create_dir_all(&self.dir)
            .and_then(|()| std::fs::write(&tmp, text))
            .and_then(|()| std::fs::rename(&tmp, &path));
        if written.is_err() {
            let _ = std::fs::remove_file(&tmp);
        }
    }
}

/// The node in `path`, if it is a complete file of "mach value" rows (finite values, two
/// columns) ending with the end line; the caller checks the Mach numbers.
fn read_node(path: &Path) -> Option<NoseFlowNode> {
    let text = std::fs::read_to_string(path).ok()?;
    if text.lines().last() != Some(NODE_FILE_END) {
        return None;
    }
    let mut node = NoseFlowNode {
        mach: Vec::new(),
        wave_drag: Vec::new(),
    };
    for row in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
    {
        let mut cols = row.split_whitespace();
        let m: f64 = cols.next()?.parse().ok()?;
        let v: f64 = cols.next()?.parse().ok()?;
        if !(m.is_finite() && v.is_finite()) || cols.next().is_some() {
            return None;
        }
        node.mach.push(m);
        node.wave_drag.push(v);
    }
    (!node.mach.is_empty()).then_some(node)
}

/// Where the `srocket` command keeps the Euler nose-flow solutions of blunt-tipped noses between runs:
/// `$SROCKET_CACHE_DIR` (empty: nowhere, memory only), else `$XDG_CACHE_HOME/srocket`, else
/// `$HOME/.cache/srocket`, else nowhere (a relative `XDG_CACHE_HOME` is ignored, as the XDG
/// base directory specification says).
pub fn cache_dir() -> Option<std::path::PathBuf> {
    let var = |name: &str| std::env::var_os(name);
    match var("SROCKET_CACHE_DIR") {
        Some(dir) if dir.is_empty() => None,
        Some(dir) => Some(dir.into()),
        None => var("XDG_CACHE_HOME")
            .filter(|d| std::path::Path::new(d).is_absolute())
            .map(|d| std::path::PathBuf::from(d).join("srocket"))
            .or_else(|| {
                var("HOME")
                    .filter(|d| !d.is_empty())
                    .map(|h| std::path::PathBuf::from(h).join(".cache/srocket"))
            }),
    }
}

/// The Euler nose-flow source of the command: the production tabulation, its nodes kept in
/// `dir` when there is one (see [`cache_dir`]), else in memory.
pub fn euler_nose_drag(dir: Option<PathBuf>) -> Arc<EulerNoseDrag> {
    let source = EulerNoseDrag::new();
    Arc::new(match dir {
        Some(dir) => source.with_store(Arc::new(NoseFlowFiles::new(dir))),
        None => source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use aero::NoseShape;

    #[test]
    fn node_files_round_trip_and_bad_ones_are_refused() {
        let tmp = tempfile::tempdir().unwrap();
        let store = NoseFlowFiles::new(tmp.path().join("cache"));
        let key = NoseFlowKey {
            fingerprint: "e1-0123456789abcdef".into(),
            shape: NoseShape::Power { n: 0.777 },
            node: 3,
            fineness: 3.0 * 2f64.powf(0.75),
        };
        let mach = EulerNoseDrag::MACH_NODES.to_vec();
        let node = NoseFlowNode {
            wave_drag: mach.iter().map(|m| 0.1 / m + 1e-17 * m).collect(),
            mach,
        };
        store.save(&key, &node);
        let path = store.path(&key);
        let back = store.load(&key).expect("written node reads back");
        assert_eq!(back.mach, node.mach);
        assert!(
            back.wave_drag
                .iter()
                .zip(&node.wave_drag)
                .all(|(a, b)| a.to_bits() == b.to_bits()),
            "not bit-exact: {back:?} vs {node:?}"
        );
        assert_eq!(
            std::fs::read_dir(tmp.path().join("cache")).unwrap().count(),
            1,
            "temporary file left"
        );
        let text = std::fs::read_to_string(&path).unwrap();
        // a file cut short anywhere (a crash, a full disk) is refused
        for cut in 0..text.len() - 1 {
            std::fs::write(&path, &text[..cut]).unwrap();
            assert!(
                store.load(&key).is_none(),
                "accepted a cut at {cut}:\n{}",
                &text[..cut]
            );
        }
        // complete files with a bad row are refused; the same rebuild of the good rows is not
        let rows: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
        let complete = |data: &[&str]| format!("{}\n{NODE_FILE_END}\n", data.join("\n"));
        let with_last = |last: &str| {
            let mut r = rows[..rows.len() - 1].to_vec();
            r.push(last);
            complete(&r)
        };
        std::fs::write(&path, complete(&rows)).unwrap();
        assert_eq!(store.load(&key), Some(back), "the rebuilt good file");
        for bad in [
            with_last("6 NaN"),       // not finite
            with_last("6 0.01 0.02"), // extra column
            with_last("6"),           // missing column
            with_last("six 0.01"),    // not a number
            complete(&[]),            // no rows
        ] {
            std::fs::write(&path, &bad).unwrap();
            assert!(store.load(&key).is_none(), "accepted:\n{bad}");
        }
        // another fingerprint, shape or node never shares the file
        let other = |f: &dyn Fn(&mut NoseFlowKey)| {
            let mut k = key.clone();
            f(&mut k);
            store.path(&k)
        };
        assert_ne!(path, other(&|k| k.node = 4));
        assert_ne!(path, other(&|k| k.shape = NoseShape::Power { n: 0.778 }));
        assert_ne!(
            path,
            other(&|k| k.fingerprint = "e2-0123456789abcdef".into())
        );
    }
}
