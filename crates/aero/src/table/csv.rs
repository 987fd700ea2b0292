//! The table as CSV: writing and reading back.

use std::io::{BufRead, Write};

use super::build::AeroTable;
use super::grid::GridBuilder;
use crate::AeroError;

/// The CSV header line.
pub(super) const CSV_HEADER: &str = "mach,reynolds,alpha_deg,beta_deg,cd,cl,cq";

impl AeroTable {
    /// Writes the table as CSV: two comment lines with the reference area and length, the
    /// header `mach,reynolds,alpha_deg,beta_deg,cd,cl,cq`, then one row per grid point in
    /// row-major order. Values are written in Rust's shortest round-trip form.
    pub fn write_csv(&self, w: &mut impl Write) -> std::io::Result<()> {
        writeln!(w, "# reference_area_m2 = {}", self.reference_area_m2)?;
        writeln!(w, "# reference_length_m = {}", self.reference_length_m)?;
        writeln!(w, "{CSV_HEADER}")?;
        let ax = &self.axes;
        for (im, m) in ax.mach.iter().enumerate() {
            for (ir, r) in ax.reynolds.iter().enumerate() {
                for (ia, a) in ax.alpha_rad.iter().enumerate() {
                    for (ib, b) in ax.beta_rad.iter().enumerate() {
                        let [cd, cl, cq] = self.data[ax.index(im, ir, ia, ib)];
                        writeln!(
                            w,
                            "{m},{r},{},{},{cd},{cl},{cq}",
                            a.to_degrees(),
                            b.to_degrees()
                        )?;
                    }
                }
            }
        }
        Ok(())
    }

    /// Reads a table written by [`AeroTable::write_csv`] (rows in any order; the grid must be
    /// complete). `source` names the input in errors (a path, or `<stdin>`).
    pub fn read_csv(r: impl BufRead, source: &str) -> Result<Self, AeroError> {
        let err = |line: usize, message: String| AeroError::Import {
            path: source.to_string(),
            line,
            message,
        };
        let mut area = None;
        let mut length = None;
        let mut header_seen = false;
        let mut grid = GridBuilder::new(source);
        for (i, line) in r.lines().enumerate() {
            let n = i + 1;
            let line = line.map_err(|e| err(n, format!("read error: {e}")))?;
            let t = line.trim();
            if t.is_empty() {
                continue;
            }
            if let Some(c) = t.strip_prefix('#') {
                if let Some((k, v)) = c.split_once('=') {
                    let v: f64 = v
                        .trim()
                        .parse()
                        .map_err(|_| err(n, format!("not a number: {:?}", v.trim())))?;
                    match k.trim() {
                        "reference_area_m2" => area = Some(v),
                        "reference_length_m" => length = Some(v),
                        _ => {}
                    }
                }
                continue;
            }
            if !header_seen {
                let names: Vec<&str> = t.split(',').map(str::trim).collect();
                if names != CSV_HEADER.split(',').collect::<Vec<_>>() {
                    return Err(err(
                        n,
                        format!("expected the header {CSV_HEADER:?}, found {t:?}"),
                    ));
                }
                header_seen = true;
                continue;
            }
            let fields: Vec<&str> = t.split(',').map(str::trim).collect();
            if fields.len() != 7 {
                return Err(err(n, format!("expected 7 fields, found {}", fields.len())));
            }
            let mut v = [0.0; 7];
            for (k, f) in fields.iter().enumerate() {
                v[k] = f.parse().map_err(|_| {
                    err(
                        n,
                        format!(
                            "column {:?}: not a number: {f:?}",
                            CSV_HEADER.split(',').nth(k).unwrap_or("?")
                        ),
                    )
                })?;
            }
            grid.push(
                n,
                [v[0], v[1], v[2].to_radians(), v[3].to_radians()],
                [v[4], v[5], v[6]],
            )?;
        }
        if !header_seen {
            return Err(err(1, format!("no header {CSV_HEADER:?}")));
        }
        let area = area.ok_or_else(|| err(1, "missing '# reference_area_m2 = ...' line".into()))?;
        let length =
            length.ok_or_else(|| err(1, "missing '# reference_length_m = ...' line".into()))?;
        grid.finish(area, length)
    }
}
