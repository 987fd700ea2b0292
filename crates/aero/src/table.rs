//! 4-D coefficient tables over (Mach, Reynolds, alpha, beta) with monotone cubic interpolation.
//!
//! The paper (section 3, step 2) interpolates the DATCOM database cubically during the
//! integration. srocket uses a tensor product of local monotone cubic (PCHIP, Fritsch-Carlson)
//! interpolations, so the transonic drag peak is not overshot: the look-up interpolates along
//! beta, then alpha, then log10(Reynolds), then Mach, each time on the (up to) four knots around
//! the point (see [`pchip`]). The Reynolds axis is interpolated in log10(Re).
//!
//! Symmetry (a configuration symmetric in its pitch and yaw planes): C_D is even in alpha and
//! in beta, C_L is odd in alpha and even in beta, C_Q is even in alpha and odd in beta. The
//! table stores alpha, beta >= 0 only; the look-up mirrors the data about 0 (ghost knots at
//! -alpha_1, -beta_1 with the parity of each coefficient), so the interpolant is smooth
//! through alpha = 0 and beta = 0 and the symmetry holds exactly.
//!
//! No silent extrapolation (READING.md item 7): a coordinate outside its axis is clamped to
//! it and [`Lookup::clamped`] is set. One exception: a Reynolds axis of length one declares the
//! data Reynolds-independent (an import with one flight condition per Mach, or a RASAero
//! export), and is not flagged.
//!
//! ```
//! use aero::{AeroTable, TableAxes};
//! let axes = TableAxes {
//!     mach: vec![0.5, 1.0, 2.0],
//!     reynolds: vec![1e7],
//!     alpha_rad: vec![0.0, 0.05, 0.1],
//!     beta_rad: vec![0.0],
//! };
//! let n = 3 * 1 * 3 * 1;
//! let cd = vec![0.3; n];
//! let cl = [0.0, 0.5, 1.0].repeat(3);
//! let cq = vec![0.0; n];
//! let table = AeroTable::from_values(axes, 0.1, 8.0, &cd, &cl, &cq).unwrap();
//! let l = table.lookup(1.5, 1e7, -0.05, 0.0);
//! assert!((l.coefficients.cl + 0.5).abs() < 1e-12 && !l.clamped);
//! ```

pub(crate) mod pchip;

pub(crate) use pchip::{end_slope_1d, interpolate_1d};

use std::io::{BufRead, Write};

use crate::predict::FlightCondition;
use crate::{AeroError, Configuration, WindCoefficients};
use pchip::Stencil;

/// The table axes. Angles in radians, all strictly increasing. alpha and beta start at 0: the
/// look-up uses the configuration's symmetry for negative angles (C_D even, C_L odd in alpha,
/// C_Q odd in beta). Every axis may have length one (the coefficients are then constant along
/// it) or two (linear interpolation along it).
#[derive(Debug, Clone, PartialEq)]
pub struct TableAxes {
    /// Mach numbers.
    pub mach: Vec<f64>,
    /// Reynolds numbers on the reference length.
    pub reynolds: Vec<f64>,
    /// Angles of attack, rad.
    pub alpha_rad: Vec<f64>,
    /// Sideslip angles, rad.
    pub beta_rad: Vec<f64>,
}

impl TableAxes {
    /// The paper's axes (section 3): Mach [0.2 .. 10] (22 values), alpha and beta
    /// [0, 1, 2, 3, 4, 5] deg, and a Reynolds axis (on the total length) 1e4, 1e5, ..., 1e9
    /// covering the flight envelope instead of the paper's [0.5 .. 2] 1e5 (READING.md item 7).
    pub fn paper_default() -> Self {
        let deg: Vec<f64> = (0..6).map(|d| f64::from(d).to_radians()).collect();
        TableAxes {
            mach: vec![
                0.2, 0.5, 0.6, 0.8, 0.9, 1.1, 1.2, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5,
                6.0, 6.5, 7.0, 7.5, 8.0, 10.0,
            ],
            reynolds: vec![1e4, 1e5, 1e6, 1e7, 1e8, 1e9],
            alpha_rad: deg.clone(),
            beta_rad: deg,
        }
    }

    /// Number of grid points.
    pub fn len(&self) -> usize {
        self.mach.len() * self.reynolds.len() * self.alpha_rad.len() * self.beta_rad.len()
    }

    /// True when some axis is empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The row-major index of grid point `(i_mach, i_re, i_alpha, i_beta)`:
    /// `((i_mach * n_re + i_re) * n_alpha + i_alpha) * n_beta + i_beta` (Mach slowest, beta
    /// fastest). This is the order of the data in [`AeroTable::from_values`] and in the CSV.
    pub fn index(&self, i_mach: usize, i_re: usize, i_alpha: usize, i_beta: usize) -> usize {
        ((i_mach * self.reynolds.len() + i_re) * self.alpha_rad.len() + i_alpha)
            * self.beta_rad.len()
            + i_beta
    }

    /// Checks every axis: non-empty, finite, strictly increasing; alpha and beta start at 0;
    /// Reynolds numbers positive.
    pub fn validate(&self) -> Result<(), AeroError> {
        check_axis("mach", &self.mach)?;
        check_axis("reynolds", &self.reynolds)?;
        check_axis("alpha_rad", &self.alpha_rad)?;
        check_axis("beta_rad", &self.beta_rad)?;
        for (axis, v) in [("alpha_rad", &self.alpha_rad), ("beta_rad", &self.beta_rad)] {
            if v[0] != 0.0 {
                return Err(AeroError::InvalidAxis {
                    axis,
                    reason: format!(
                        "must start at 0 (negative angles come from symmetry), starts at {}",
                        v[0]
                    ),
                });
            }
        }
        if self.mach[0] < 0.0 {
            return Err(AeroError::InvalidAxis {
                axis: "mach",
                reason: format!("value {} at index 0 is negative", self.mach[0]),
            });
        }
        if self.reynolds[0] <= 0.0 {
            return Err(AeroError::InvalidAxis {
                axis: "reynolds",
                reason: format!("value {} at index 0 is not positive", self.reynolds[0]),
            });
        }
        Ok(())
    }
}

fn check_axis(axis: &'static str, v: &[f64]) -> Result<(), AeroError> {
    if v.is_empty() {
        return Err(AeroError::InvalidAxis {
            axis,
            reason: "is empty".into(),
        });
    }
    for (i, &x) in v.iter().enumerate() {
        if !x.is_finite() {
            return Err(AeroError::InvalidAxis {
                axis,
                reason: format!("value {x} at index {i} is not finite"),
            });
        }
        if i > 0 && x <= v[i - 1] {
            return Err(AeroError::InvalidAxis {
                axis,
                reason: format!(
                    "not strictly increasing: value {x} at index {i} follows {} at index {}",
                    v[i - 1],
                    i - 1
                ),
            });
        }
    }
    Ok(())
}

/// The result of one table look-up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lookup {
    /// Interpolated coefficients.
    pub coefficients: WindCoefficients,
    /// True when any coordinate was outside its axis and was clamped to it.
    pub clamped: bool,
}

/// One axis prepared for the look-up.
#[derive(Debug, Clone, PartialEq)]
struct Axis {
    /// Knots in the interpolation coordinate (log10 for Reynolds), mirrored about 0 for the
    /// angles: `[-a_{n-1}, ..., -a_1, 0, a_1, ..., a_{n-1}]`.
    knots: Vec<f64>,
    /// For every knot: offset of its data in the interleaved table (real index times stride).
    offset: Vec<usize>,
    /// For every knot: true for a mirrored (ghost) knot.
    ghost: Vec<bool>,
    /// Clamp range in the interpolation coordinate.
    lo: f64,
    hi: f64,
    /// Coordinates off a length-one axis are not flagged (Reynolds).
    exempt_single: bool,
}

impl Axis {
    fn new(values: &[f64], stride: usize, mirrored: bool, log: bool, exempt_single: bool) -> Self {
        let map = |x: f64| if log { x.log10() } else { x };
        let mut knots = Vec::new();
        let mut offset = Vec::new();
        let mut ghost = Vec::new();
        if mirrored {
            for (i, &x) in values.iter().enumerate().skip(1).rev() {
                knots.push(-map(x));
                offset.push(i * stride);
                ghost.push(true);
            }
        }
        for (i, &x) in values.iter().enumerate() {
            knots.push(map(x));
            offset.push(i * stride);
            ghost.push(false);
        }
        Axis {
            knots,
            offset,
            ghost,
            lo: map(values[0]),
            hi: map(values[values.len() - 1]),
            exempt_single,
        }
    }

    /// Clamps `x`, finds its stencil and writes the data offsets and ghost flags of the
    /// stencil knots. Returns (stencil, clamped).
    #[inline(always)]
    fn locate(&self, x: f64, offs: &mut [usize; 4], ghosts: &mut [bool; 4]) -> (Stencil, bool) {
        let n = self.knots.len();
        if n == 1 {
            offs[0] = self.offset[0];
            ghosts[0] = false;
            let clamped = !self.exempt_single && x != self.lo;
            return (Stencil::single(), clamped);
        }
        let clamped = !(x >= self.lo && x <= self.hi);
        let xc = if x < self.lo {
            self.lo
        } else if x > self.hi {
            self.hi
        } else {
            x
        };
        let i = pchip::interval(&self.knots, xc);
        let st = Stencil::new(&self.knots, i, xc);
        let first = i.saturating_sub(1);
        offs[..st.n].copy_from_slice(&self.offset[first..first + st.n]);
        ghosts[..st.n].copy_from_slice(&self.ghost[first..first + st.n]);
        (st, clamped)
    }
}

/// C_D, C_L, C_Q tabulated on [`TableAxes`].
#[derive(Debug, Clone, PartialEq)]
pub struct AeroTable {
    axes: TableAxes,
    reference_area_m2: f64,
    reference_length_m: f64,
    /// `[cd, cl, cq]` per grid point, row-major (see [`TableAxes::index`]).
    data: Vec<[f64; 3]>,
    /// PCHIP derivatives of `data` along beta at every grid point (the first reduction of the
    /// look-up works on raw data, so its knot derivatives are fixed).
    dbeta: Vec<[f64; 3]>,
    prepared: [Axis; 4],
}

impl AeroTable {
    /// Builds a table by predicting every grid point of `axes` for `config` with
    /// [`Predictor`](crate::predict::Predictor) (reference area pi d^2/4, eq. 13; reference
    /// length the total length), the supersonic nose wave drag from `nose_flow`.
    pub fn predict(
        config: &Configuration,
        axes: &TableAxes,
        nose_flow: &dyn crate::predict::NoseWaveDrag,
    ) -> Result<Self, AeroError> {
        axes.validate()?;
        let p = crate::predict::Predictor::new(config, nose_flow)?;
        // same row-major order as the table (Mach slowest, beta fastest)
        let data = p
            .coefficients_grid(&axes.mach, &axes.reynolds, &axes.alpha_rad, &axes.beta_rad)
            .into_iter()
            .map(|w| [w.cd, w.cl, w.cq])
            .collect();
        Self::build(
            axes.clone(),
            p.reference_area_m2(),
            p.reference_length_m(),
            data,
        )
    }

    /// Builds a table by evaluating `f` at every grid point (in row-major order).
    pub fn from_fn(
        axes: TableAxes,
        reference_area_m2: f64,
        reference_length_m: f64,
        mut f: impl FnMut(FlightCondition) -> Result<WindCoefficients, AeroError>,
    ) -> Result<Self, AeroError> {
        axes.validate()?;
        let mut data = Vec::with_capacity(axes.len());
        for &mach in &axes.mach {
            for &reynolds in &axes.reynolds {
                for &alpha_rad in &axes.alpha_rad {
                    for &beta_rad in &axes.beta_rad {
                        let w = f(FlightCondition {
                            mach,
                            reynolds,
                            alpha_rad,
                            beta_rad,
                        })?;
                        data.push([w.cd, w.cl, w.cq]);
                    }
                }
            }
        }
        Self::build(axes, reference_area_m2, reference_length_m, data)
    }

    /// Builds a table from the three coefficient arrays, each of `axes.len()` values in
    /// row-major order: Mach slowest, then Reynolds, then alpha, beta fastest (see
    /// [`TableAxes::index`]).
    pub fn from_values(
        axes: TableAxes,
        reference_area_m2: f64,
        reference_length_m: f64,
        cd: &[f64],
        cl: &[f64],
        cq: &[f64],
    ) -> Result<Self, AeroError> {
        axes.validate()?;
        let n = axes.len();
        for v in [cd, cl, cq] {
            if v.len() != n {
                return Err(AeroError::ShapeMismatch {
                    expected: n,
                    actual: v.len(),
                });
            }
        }
        let data = (0..n).map(|i| [cd[i], cl[i], cq[i]]).collect();
        Self::build(axes, reference_area_m2, reference_length_m, data)
    }

    fn build(
        axes: TableAxes,
        reference_area_m2: f64,
        reference_length_m: f64,
        data: Vec<[f64; 3]>,
    ) -> Result<Self, AeroError> {
        axes.validate()?;
        for (what, value) in [
            ("reference_area_m2", reference_area_m2),
            ("reference_length_m", reference_length_m),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(AeroError::InvalidGeometry {
                    what: what.into(),
                    value,
                    allowed: "finite and > 0".into(),
                });
            }
        }
        if data.len() != axes.len() {
            return Err(AeroError::ShapeMismatch {
                expected: axes.len(),
                actual: data.len(),
            });
        }
        for (i, v) in data.iter().enumerate() {
            if let Some(k) = v.iter().position(|x| !x.is_finite()) {
                let (m, r, a, b) = unindex(&axes, i);
                return Err(AeroError::InvalidAxis {
                    axis: ["cd", "cl", "cq"][k],
                    reason: format!(
                        "data value {} is not finite at mach {}, reynolds {}, alpha {} deg, \
                         beta {} deg",
                        v[k],
                        axes.mach[m],
                        axes.reynolds[r],
                        axes.alpha_rad[a].to_degrees(),
                        axes.beta_rad[b].to_degrees()
                    ),
                });
            }
        }
        let nb = axes.beta_rad.len();
        let na = axes.alpha_rad.len();
        let nr = axes.reynolds.len();
        let prepared = [
            Axis::new(&axes.mach, nr * na * nb, false, false, false),
            Axis::new(&axes.reynolds, na * nb, false, true, true),
            Axis::new(&axes.alpha_rad, nb, true, false, false),
            Axis::new(&axes.beta_rad, 1, true, false, false),
        ];
        let dbeta = beta_derivatives(&prepared[3], &data, nb);
        Ok(AeroTable {
            axes,
            reference_area_m2,
            reference_length_m,
            data,
            dbeta,
            prepared,
        })
    }

    /// The axes.
    pub fn axes(&self) -> &TableAxes {
        &self.axes
    }

    /// Reference area, m^2.
    pub fn reference_area_m2(&self) -> f64 {
        self.reference_area_m2
    }

    /// Reference length for the Reynolds number, m.
    pub fn reference_length_m(&self) -> f64 {
        self.reference_length_m
    }

    /// The tabulated coefficients at grid point `(i_mach, i_re, i_alpha, i_beta)`.
    pub fn at(
        &self,
        i_mach: usize,
        i_re: usize,
        i_alpha: usize,
        i_beta: usize,
    ) -> WindCoefficients {
        let [cd, cl, cq] = self.data[self.axes.index(i_mach, i_re, i_alpha, i_beta)];
        WindCoefficients { cd, cl, cq }
    }

    /// Interpolates at one condition; angles in radians, of either sign. A NaN coordinate
    /// gives NaN coefficients and `clamped = true`. No allocation.
    pub fn lookup(&self, mach: f64, reynolds: f64, alpha_rad: f64, beta_rad: f64) -> Lookup {
        if mach.is_nan() || reynolds.is_nan() || alpha_rad.is_nan() || beta_rad.is_nan() {
            return Lookup {
                coefficients: WindCoefficients {
                    cd: f64::NAN,
                    cl: f64::NAN,
                    cq: f64::NAN,
                },
                clamped: true,
            };
        }
        let [am, ar, aa, ab] = &self.prepared;
        let mut om = [0; 4];
        let mut or = [0; 4];
        let mut oa = [0; 4];
        let mut gm = [false; 4];
        let mut gr = [false; 4];
        let mut ga = [false; 4];
        let (sm, cm) = am.locate(mach, &mut om, &mut gm);
        let (sr, cr) = ar.locate(reynolds.max(f64::MIN_POSITIVE).log10(), &mut or, &mut gr);
        let (sa, ca) = aa.locate(alpha_rad.abs(), &mut oa, &mut ga);
        // beta: Hermite on the two knots of the interval with the precomputed derivatives
        let (xb, cb) = {
            let x = beta_rad.abs();
            (x.min(ab.hi), x > ab.hi) // x is not NaN here
        };
        let (b0, b1, hb) = if ab.knots.len() == 1 {
            (0, 0, [1.0, 0.0, 0.0, 0.0])
        } else {
            let i = pchip::interval(&ab.knots, xb);
            let h = ab.knots[i + 1] - ab.knots[i];
            let t = (xb - ab.knots[i]) / h;
            let omt = 1.0 - t;
            let basis = [
                (1.0 + 2.0 * t) * omt * omt,
                t * t * (3.0 - 2.0 * t),
                h * t * omt * omt,
                h * t * t * (t - 1.0),
            ];
            (ab.offset[i], ab.offset[i + 1], basis)
        };

        let mut ym = [[0.0; 3]; 4];
        for im in 0..sm.n {
            let mut yr = [[0.0; 3]; 4];
            for ir in 0..sr.n {
                let mut ya = [[0.0; 3]; 4];
                for ia in 0..sa.n {
                    let base = om[im] + or[ir] + oa[ia];
                    let (v0, v1) = (self.data[base + b0], self.data[base + b1]);
                    let (d0, d1) = (self.dbeta[base + b0], self.dbeta[base + b1]);
                    let mut y = [0.0; 3];
                    for k in 0..3 {
                        y[k] = hb[0] * v0[k] + hb[1] * v1[k] + hb[2] * d0[k] + hb[3] * d1[k];
                    }
                    // ghost alpha knots carry the parity: C_L odd in alpha
                    if ga[ia] {
                        y[1] = -y[1];
                    }
                    ya[ia] = y;
                }
                yr[ir] = sa.eval(&ya);
            }
            ym[im] = sr.eval(&yr);
        }
        let [cd, mut cl, mut cq] = sm.eval(&ym);
        if alpha_rad < 0.0 {
            cl = -cl;
        }
        if beta_rad < 0.0 {
            cq = -cq;
        }
        Lookup {
            coefficients: WindCoefficients { cd, cl, cq },
            clamped: cm || cr || ca || cb,
        }
    }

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

const CSV_HEADER: &str = "mach,reynolds,alpha_deg,beta_deg,cd,cl,cq";

/// Derivatives along beta on the mirrored beta axis (C_Q odd, C_D and C_L even in beta) at
/// every real knot of every beta line.
fn beta_derivatives(beta: &Axis, data: &[[f64; 3]], nb: usize) -> Vec<[f64; 3]> {
    let mut out = vec![[0.0; 3]; data.len()];
    let n_ext = beta.knots.len();
    let first_real = n_ext - nb;
    let mut line = vec![0.0; n_ext];
    for start in (0..data.len()).step_by(nb) {
        for k in 0..3 {
            for (j, y) in line.iter_mut().enumerate() {
                let v = data[start + beta.offset[j]][k];
                *y = if beta.ghost[j] && k == 2 { -v } else { v };
            }
            let d = pchip::knot_derivatives(&beta.knots, &line);
            for ib in 0..nb {
                out[start + ib][k] = d[first_real + ib];
            }
        }
    }
    out
}

fn unindex(axes: &TableAxes, mut i: usize) -> (usize, usize, usize, usize) {
    let b = i % axes.beta_rad.len();
    i /= axes.beta_rad.len();
    let a = i % axes.alpha_rad.len();
    i /= axes.alpha_rad.len();
    let r = i % axes.reynolds.len();
    (i / axes.reynolds.len(), r, a, b)
}

/// Collects scattered grid points (from a CSV or an imported file, each with its line) and
/// assembles them into a table, rejecting duplicates and incomplete grids with the line.
#[derive(Debug)]
pub(crate) struct GridBuilder {
    source: String,
    /// (mach, reynolds, alpha_rad, beta_rad), coefficients, line.
    points: Vec<([f64; 4], [f64; 3], usize)>,
}

/// Two coordinates closer than this (relative) are the same knot.
const SAME_KNOT_REL: f64 = 1e-9;

fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= SAME_KNOT_REL * a.abs().max(b.abs()).max(1e-300) || a == b
}

impl GridBuilder {
    pub(crate) fn new(source: &str) -> Self {
        GridBuilder {
            source: source.to_string(),
            points: Vec::new(),
        }
    }

    fn err(&self, line: usize, message: String) -> AeroError {
        AeroError::Import {
            path: self.source.clone(),
            line,
            message,
        }
    }

    /// Adds one point; coordinates (mach, reynolds, alpha_rad, beta_rad).
    pub(crate) fn push(
        &mut self,
        line: usize,
        coords: [f64; 4],
        coefficients: [f64; 3],
    ) -> Result<(), AeroError> {
        for (k, name) in ["mach", "reynolds", "alpha", "beta"].iter().enumerate() {
            if !coords[k].is_finite() {
                return Err(self.err(line, format!("{name} = {} is not finite", coords[k])));
            }
        }
        if let Some(k) = coefficients.iter().position(|c| !c.is_finite()) {
            return Err(self.err(
                line,
                format!(
                    "{} = {} is not finite",
                    ["cd", "cl", "cq"][k],
                    coefficients[k]
                ),
            ));
        }
        self.points.push((coords, coefficients, line));
        Ok(())
    }

    /// Assembles the table.
    pub(crate) fn finish(
        self,
        reference_area_m2: f64,
        reference_length_m: f64,
    ) -> Result<AeroTable, AeroError> {
        if self.points.is_empty() {
            return Err(self.err(1, "no data rows".into()));
        }
        let first_line = self.points.iter().map(|p| p.2).min().unwrap_or(1);
        let mut knots: [Vec<f64>; 4] = Default::default();
        for (k, axis) in knots.iter_mut().enumerate() {
            let mut v: Vec<f64> = self.points.iter().map(|p| p.0[k]).collect();
            v.sort_by(f64::total_cmp);
            v.dedup_by(|a, b| same(*a, *b));
            *axis = v;
        }
        let [mach, reynolds, alpha_rad, beta_rad] = knots;
        let axes = TableAxes {
            mach,
            reynolds,
            alpha_rad,
            beta_rad,
        };
        axes.validate()
            .map_err(|e| self.err(first_line, format!("the grid in the file: {e}")))?;
        let find = |v: &[f64], x: f64| v.iter().position(|&k| same(k, x));
        let mut slot: Vec<Option<usize>> = vec![None; axes.len()];
        let mut data = vec![[0.0; 3]; axes.len()];
        for (c, coef, line) in &self.points {
            let idx = axes.index(
                find(&axes.mach, c[0]).unwrap_or(0),
                find(&axes.reynolds, c[1]).unwrap_or(0),
                find(&axes.alpha_rad, c[2]).unwrap_or(0),
                find(&axes.beta_rad, c[3]).unwrap_or(0),
            );
            if let Some(prev) = slot[idx] {
                return Err(self.err(
                    *line,
                    format!(
                        "duplicate point mach {}, reynolds {}, alpha {} deg, beta {} deg \
                         (first at line {prev})",
                        c[0],
                        c[1],
                        c[2].to_degrees(),
                        c[3].to_degrees()
                    ),
                ));
            }
            slot[idx] = Some(*line);
            data[idx] = *coef;
        }
        if let Some(missing) = slot.iter().position(Option::is_none) {
            let (m, r, a, b) = unindex(&axes, missing);
            // name the first line of the Mach block that lacks the point
            let line = self
                .points
                .iter()
                .filter(|p| same(p.0[0], axes.mach[m]))
                .map(|p| p.2)
                .min()
                .unwrap_or(first_line);
            return Err(self.err(
                line,
                format!(
                    "grid not complete: no point for mach {}, reynolds {}, alpha {} deg, beta {} deg \
                     (axes {} mach x {} reynolds x {} alpha x {} beta)",
                    axes.mach[m],
                    axes.reynolds[r],
                    axes.alpha_rad[a].to_degrees(),
                    axes.beta_rad[b].to_degrees(),
                    axes.mach.len(),
                    axes.reynolds.len(),
                    axes.alpha_rad.len(),
                    axes.beta_rad.len()
                ),
            ));
        }
        AeroTable::build(axes, reference_area_m2, reference_length_m, data)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axes(m: &[f64], r: &[f64], a_deg: &[f64], b_deg: &[f64]) -> TableAxes {
        TableAxes {
            mach: m.to_vec(),
            reynolds: r.to_vec(),
            alpha_rad: a_deg.iter().map(|d| d.to_radians()).collect(),
            beta_rad: b_deg.iter().map(|d| d.to_radians()).collect(),
        }
    }

    /// A smooth synthetic rocket-like field with a transonic drag peak.
    fn synthetic(c: FlightCondition) -> WindCoefficients {
        let m = c.mach;
        let peak = 0.5 * (-((m - 1.1) / 0.15).powi(2)).exp();
        let re = c.reynolds.log10();
        let at2 = c.alpha_rad.powi(2) + c.beta_rad.powi(2);
        WindCoefficients {
            cd: 0.3 + peak + 0.02 * (9.0 - re) / 5.0 + 3.0 * at2,
            cl: (10.0 + m) * c.alpha_rad * (1.0 + 0.1 * c.beta_rad.powi(2)),
            cq: -(10.0 + m) * c.beta_rad * (1.0 + 0.1 * c.alpha_rad.powi(2)),
        }
    }

    fn paper_table() -> AeroTable {
        AeroTable::from_fn(TableAxes::paper_default(), 0.1, 7.3, |c| Ok(synthetic(c))).unwrap()
    }

    #[test]
    fn paper_default_axes_are_valid() {
        let a = TableAxes::paper_default();
        a.validate().unwrap();
        assert_eq!(a.mach.len(), 22);
        assert_eq!(a.alpha_rad.len(), 6);
        assert!((a.beta_rad[5] - 5f64.to_radians()).abs() < 1e-15);
        assert_eq!(a.len(), 22 * 6 * 6 * 6);
    }

    #[test]
    fn reproduces_the_knots_exactly() {
        let t = paper_table();
        let ax = t.axes().clone();
        for (im, &m) in ax.mach.iter().enumerate() {
            for (ir, &r) in ax.reynolds.iter().enumerate() {
                for (ia, &a) in ax.alpha_rad.iter().enumerate() {
                    for (ib, &b) in ax.beta_rad.iter().enumerate() {
                        let want = t.at(im, ir, ia, ib);
                        let l = t.lookup(m, r, a, b);
                        let got = l.coefficients;
                        // exact up to the log10 round trip of the Reynolds knot
                        let tol = 1e-12;
                        assert!(!l.clamped, "knot ({m}, {r}, {a}, {b}) flagged clamped");
                        for (w, g) in [(want.cd, got.cd), (want.cl, got.cl), (want.cq, got.cq)] {
                            assert!(
                                (w - g).abs() <= tol * w.abs().max(1.0),
                                "knot ({m}, {r}, {a}, {b}): expected {w}, got {g}, tol {tol}"
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn reproduces_a_multilinear_function_between_knots() {
        // f = (1 + 2 M)(3 - log10 Re)(1 + 4 a)(2 + b^... ) linear in each coordinate is
        // reproduced by the tensor product of PCHIPs (each 1-D PCHIP is exact on lines).
        // Use odd/even-compatible forms: cd = (1 + M)(2 + 0.1 lg Re), cl = alpha (1 + M), cq =
        // -beta (2 + lg Re).
        let ax = axes(
            &[0.3, 0.7, 1.0, 2.2, 4.0],
            &[1e5, 1e6, 1e8],
            &[0.0, 1.0, 2.5, 5.0],
            &[0.0, 2.0, 3.0, 5.0],
        );
        let f = |m: f64, r: f64, a: f64, b: f64| {
            let lg = r.log10();
            [(1.0 + m) * (2.0 + 0.1 * lg), a * (1.0 + m), -b * (2.0 + lg)]
        };
        let t = AeroTable::from_fn(ax, 1.0, 1.0, |c| {
            let v = f(c.mach, c.reynolds, c.alpha_rad, c.beta_rad);
            Ok(WindCoefficients {
                cd: v[0],
                cl: v[1],
                cq: v[2],
            })
        })
        .unwrap();
        for k in 0..200 {
            let s = k as f64 / 199.0;
            let m = 0.3 + 3.7 * s;
            let r = 10f64.powf(5.0 + 3.0 * (s * 7.3).fract());
            let a = (-5.0 + 10.0 * (s * 3.1).fract()).to_radians();
            let b = (-5.0 + 10.0 * (s * 5.7).fract()).to_radians();
            let got = t.lookup(m, r, a, b);
            let want = f(m, r, a, b);
            let g = [
                got.coefficients.cd,
                got.coefficients.cl,
                got.coefficients.cq,
            ];
            for j in 0..3 {
                assert!(
                    (g[j] - want[j]).abs() < 1e-12,
                    "({m}, {r}, {a}, {b}) coef {j}: expected {}, got {}, tol 1e-12",
                    want[j],
                    g[j]
                );
            }
            assert!(!got.clamped);
        }
    }

    #[test]
    fn reproduces_a_cubic_in_mach_to_interpolation_accuracy() {
        // PCHIP is third-order accurate for smooth data; on a fine Mach grid a cubic is
        // matched to O(h^3). Monotone cubic on [0.2, 3]: f = 1 + M + 0.2 M^3.
        let mach: Vec<f64> = (0..57).map(|i| 0.2 + 0.05 * i as f64).collect();
        let ax = TableAxes {
            mach,
            reynolds: vec![1e7],
            alpha_rad: vec![0.0],
            beta_rad: vec![0.0],
        };
        let f = |m: f64| 1.0 + m + 0.2 * m.powi(3);
        let t = AeroTable::from_fn(ax, 1.0, 1.0, |c| {
            Ok(WindCoefficients {
                cd: f(c.mach),
                cl: 0.0,
                cq: 0.0,
            })
        })
        .unwrap();
        let mut worst: f64 = 0.0;
        for k in 0..1000 {
            let m = 0.2 + 2.8 * k as f64 / 999.0;
            worst = worst.max((t.lookup(m, 1e7, 0.0, 0.0).coefficients.cd - f(m)).abs());
        }
        // h = 0.05, f''' = 1.2: the PCHIP error bound is of order h^3 f''' ~ 1.5e-4
        let tol = 2e-4;
        assert!(worst < tol, "max error {worst}, tol {tol}");
    }

    #[test]
    fn monotone_data_give_monotone_interpolants_without_overshoot() {
        // A transonic step in drag: monotone rising then flat; the interpolant must stay within
        // [min, max] of the data and be monotone.
        let mach = vec![0.2, 0.5, 0.6, 0.8, 0.9, 1.1, 1.2, 1.5, 2.0, 3.0];
        let cd = vec![0.30, 0.30, 0.31, 0.33, 0.45, 0.80, 0.80, 0.80, 0.80, 0.80];
        let ax = TableAxes {
            mach: mach.clone(),
            reynolds: vec![1e6, 1e8],
            alpha_rad: vec![0.0, 0.1],
            beta_rad: vec![0.0],
        };
        let n = ax.len();
        let mut cdv = Vec::with_capacity(n);
        for &c in &cd {
            cdv.extend_from_slice(&[c, c + 0.01, c, c + 0.01]);
        }
        let t = AeroTable::from_values(ax, 1.0, 1.0, &cdv, &vec![0.0; n], &vec![0.0; n]).unwrap();
        let mut prev = f64::NEG_INFINITY;
        for k in 0..=3000 {
            let m = 0.2 + 2.8 * k as f64 / 3000.0;
            let v = t.lookup(m, 1e7, 0.03, 0.0).coefficients.cd;
            assert!(
                v >= prev - 1e-15,
                "not monotone at mach {m}: {v} after {prev}"
            );
            assert!(
                (0.30..=0.81 + 1e-12).contains(&v),
                "overshoot at mach {m}: {v} outside [0.30, 0.81]"
            );
            prev = v;
        }
        // the flat supersonic part stays flat (no ringing after the peak)
        let flat = t.lookup(1.3, 1e6, 0.0, 0.0).coefficients.cd;
        assert!(
            (flat - 0.80).abs() < 1e-15,
            "expected 0.80 on the plateau, got {flat}"
        );
    }

    #[test]
    fn symmetry_in_alpha_and_beta() {
        let t = paper_table();
        let (m, r) = (1.7, 3e6);
        for &(a, b) in &[(0.02, 0.03), (0.07, 0.001), (0.004, 0.06)] {
            let pp = t.lookup(m, r, a, b).coefficients;
            let np = t.lookup(m, r, -a, b).coefficients;
            let pn = t.lookup(m, r, a, -b).coefficients;
            let nn = t.lookup(m, r, -a, -b).coefficients;
            let eq = |x: f64, y: f64| (x - y).abs() <= 1e-15 * x.abs().max(1.0);
            assert!(
                eq(pp.cd, np.cd) && eq(pp.cd, pn.cd) && eq(pp.cd, nn.cd),
                "cd even"
            );
            assert!(
                eq(pp.cl, -np.cl) && eq(pp.cl, pn.cl) && eq(pp.cl, -nn.cl),
                "cl odd in a"
            );
            assert!(
                eq(pp.cq, np.cq) && eq(pp.cq, -pn.cq) && eq(pp.cq, -nn.cq),
                "cq odd in b"
            );
        }
        // smooth through zero: C_L is nearly linear across alpha = 0 (ghost knots)
        let d = 1e-4;
        let slope_pos = t.lookup(m, r, d, 0.0).coefficients.cl / d;
        let want = 10.0 + m;
        assert!(
            (slope_pos - want).abs() < 0.05 * want,
            "CL_alpha near 0: expected about {want}, got {slope_pos}, tol 5 %"
        );
        let cd0 = t.lookup(m, r, 0.0, 0.0).coefficients.cd;
        let cd1 = t.lookup(m, r, d, 0.0).coefficients.cd;
        assert!(
            (cd1 - cd0).abs() < 1e-6,
            "C_D has no kink at alpha = 0: dC_D = {} for d alpha = {d}, tol 1e-6",
            cd1 - cd0
        );
    }

    #[test]
    fn clamping_is_flagged() {
        let t = paper_table();
        assert!(!t.lookup(2.0, 1e7, 0.03, 0.01).clamped);
        for &(m, r, a, b) in &[
            (0.05, 1e7, 0.0, 0.0),
            (12.0, 1e7, 0.0, 0.0),
            (2.0, 1e3, 0.0, 0.0),
            (2.0, 2e9, 0.0, 0.0),
            (2.0, 1e7, 0.2, 0.0),
            (2.0, 1e7, -0.2, 0.0),
            (2.0, 1e7, 0.0, 0.2),
        ] {
            let l = t.lookup(m, r, a, b);
            assert!(l.clamped, "({m}, {r}, {a}, {b}) must be flagged");
        }
        // clamped values are the edge values
        let edge = t.lookup(10.0, 1e7, 0.0, 0.0).coefficients;
        let off = t.lookup(14.0, 1e7, 0.0, 0.0).coefficients;
        assert_eq!(edge, off);
        let l = t.lookup(f64::NAN, 1e7, 0.0, 0.0);
        assert!(l.clamped && l.coefficients.cd.is_nan());
    }

    #[test]
    fn axes_of_length_one_and_two() {
        let ax = axes(&[0.5, 2.0], &[1e6], &[0.0, 4.0], &[0.0]);
        let cd = [0.2, 0.3, 0.4, 0.6];
        let cl = [0.0, 0.4, 0.0, 0.8];
        let t = AeroTable::from_values(ax, 1.0, 1.0, &cd, &cl, &[0.0; 4]).unwrap();
        let l = t.lookup(1.25, 5e7, 2f64.to_radians(), 0.0);
        // Reynolds axis of length one: not flagged; Mach of length two: linear
        assert!(!l.clamped);
        let want_cl = 0.5 * (0.2 + 0.4);
        assert!(
            (l.coefficients.cl - want_cl).abs() < 1e-12,
            "cl {}",
            l.coefficients.cl
        );
        // sideslip off a single beta = 0 knot is flagged
        assert!(t.lookup(1.0, 1e6, 0.0, 0.01).clamped);
    }

    #[test]
    fn validation_names_axis_and_value() {
        let mut a = TableAxes::paper_default();
        a.mach[3] = a.mach[2];
        let e = a.validate().unwrap_err();
        assert!(
            matches!(e, AeroError::InvalidAxis { axis: "mach", .. }),
            "{e}"
        );
        assert!(
            e.to_string().contains("0.6") && e.to_string().contains("index 3"),
            "{e}"
        );

        let mut a = TableAxes::paper_default();
        a.alpha_rad[0] = 0.01;
        let e = a.validate().unwrap_err();
        assert!(
            matches!(
                e,
                AeroError::InvalidAxis {
                    axis: "alpha_rad",
                    ..
                }
            ),
            "{e}"
        );
        assert!(e.to_string().contains("0.01"), "{e}");

        let mut a = TableAxes::paper_default();
        a.reynolds[0] = -5.0;
        let e = a.validate().unwrap_err();
        assert!(
            matches!(
                e,
                AeroError::InvalidAxis {
                    axis: "reynolds",
                    ..
                }
            ),
            "{e}"
        );
        assert!(e.to_string().contains("-5"), "{e}");

        let mut a = TableAxes::paper_default();
        a.beta_rad[2] = f64::NAN;
        let e = a.validate().unwrap_err();
        assert!(
            matches!(
                e,
                AeroError::InvalidAxis {
                    axis: "beta_rad",
                    ..
                }
            ),
            "{e}"
        );
        assert!(e.to_string().contains("NaN"), "{e}");

        let mut a = TableAxes::paper_default();
        a.reynolds.clear();
        assert!(matches!(
            a.validate(),
            Err(AeroError::InvalidAxis {
                axis: "reynolds",
                ..
            })
        ));

        let a = TableAxes::paper_default();
        let n = a.len();
        let e =
            AeroTable::from_values(a, 1.0, 1.0, &vec![0.0; n], &vec![0.0; n - 1], &vec![0.0; n])
                .unwrap_err();
        assert_eq!(
            e,
            AeroError::ShapeMismatch {
                expected: n,
                actual: n - 1
            }
        );
    }

    /// The paper's configuration l = 7.29 m, d = 0.36 m (READING.md items 2-3, Table 5).
    fn paper_config() -> Configuration {
        use crate::{Body, FinProfile, FinSet, FinThickness, Nose, NoseShape};
        let (l, d) = (7.29, 0.36);
        let l_nose = 0.17 * l;
        let a_p = (l - l_nose) * d;
        let h_c = (4.0 / 3.0 * a_p / 45.0_f64).sqrt();
        let h_t = (2.0 * a_p / 12.0_f64).sqrt();
        let fin = |root: f64, tip: f64, le: f64| FinSet {
            count: 4,
            root_chord_m: root,
            tip_chord_m: tip,
            span_m: root,
            le_sweep_rad: ((root - tip) / root).atan(),
            le_position_m: le,
            thickness: FinThickness::Ratio(0.05),
            profile: FinProfile::DoubleWedge,
        };
        Configuration {
            nose: Nose {
                shape: NoseShape::TANGENT_PARABOLA,
                length_m: l_nose,
                base_diameter_m: d,
            },
            body: Body {
                diameter_m: d,
                length_m: l - l_nose,
            },
            boattail: None,
            fin_sets: vec![fin(h_c, 0.5 * h_c, l_nose + 0.4), fin(h_t, 0.0, l - h_t)],
        }
    }

    #[test]
    fn predicted_table_matches_the_predictor_and_does_not_overshoot() {
        let config = paper_config();
        let axes = TableAxes::paper_default();
        let nose = crate::predict::SurfaceLawNoseDrag;
        let t = AeroTable::predict(&config, &axes, &nose).unwrap();
        let p = crate::predict::Predictor::new(&config, &nose).unwrap();
        assert_eq!(t.reference_area_m2(), config.reference_area_m2());
        assert_eq!(t.reference_length_m(), config.total_length_m());
        for &(im, ir, ia, ib) in &[(0, 0, 0, 0), (5, 3, 2, 1), (21, 5, 5, 5), (7, 2, 0, 3)] {
            let want = p.coefficients(FlightCondition {
                mach: axes.mach[im],
                reynolds: axes.reynolds[ir],
                alpha_rad: axes.alpha_rad[ia],
                beta_rad: axes.beta_rad[ib],
            });
            assert_eq!(
                t.at(im, ir, ia, ib),
                want,
                "grid point ({im}, {ir}, {ia}, {ib})"
            );
        }
        // along Mach (alpha = beta = 0, Re on a knot) each interval stays inside the range of
        // its two knots: no overshoot of the transonic drag peak
        for ir in [1, 3] {
            let re = axes.reynolds[ir];
            for im in 0..axes.mach.len() - 1 {
                let (y0, y1) = (t.at(im, ir, 0, 0).cd, t.at(im + 1, ir, 0, 0).cd);
                let (lo, hi) = (y0.min(y1), y0.max(y1));
                for k in 1..20 {
                    let m = axes.mach[im] + (axes.mach[im + 1] - axes.mach[im]) * k as f64 / 20.0;
                    let v = t.lookup(m, re, 0.0, 0.0).coefficients.cd;
                    let tol = 1e-12 * hi.abs();
                    assert!(
                        v >= lo - tol && v <= hi + tol,
                        "mach {m}: C_D {v} outside [{lo}, {hi}] of its knots"
                    );
                }
            }
        }
    }

    #[test]
    fn csv_round_trip() {
        let ax = axes(&[0.5, 1.2, 3.0], &[1e5, 1e7], &[0.0, 2.0, 5.0], &[0.0, 1.0]);
        let t = AeroTable::from_fn(ax, 0.0123, 7.29, |c| Ok(synthetic(c))).unwrap();
        let mut buf = Vec::new();
        t.write_csv(&mut buf).unwrap();
        let text = String::from_utf8(buf).unwrap();
        assert!(text.lines().nth(2) == Some(CSV_HEADER), "{text}");
        let back = AeroTable::read_csv(text.as_bytes(), "<mem>").unwrap();
        assert_eq!(back.reference_area_m2(), 0.0123);
        assert_eq!(back.reference_length_m(), 7.29);
        assert_eq!(back.axes().mach, t.axes().mach);
        assert_eq!(back.axes().reynolds, t.axes().reynolds);
        for (x, y) in back.axes().alpha_rad.iter().zip(&t.axes().alpha_rad) {
            assert!((x - y).abs() < 1e-16, "alpha {x} vs {y}");
        }
        assert_eq!(back.data, t.data);
        // reversed row order reads back the same table
        let mut lines: Vec<&str> = text.lines().collect();
        lines[3..].reverse();
        let rev = AeroTable::read_csv(lines.join("\n").as_bytes(), "<mem>").unwrap();
        assert_eq!(rev.data, t.data);
    }

    #[test]
    fn csv_errors_name_the_line() {
        let good = "# reference_area_m2 = 1\n# reference_length_m = 2\n\
                    mach,reynolds,alpha_deg,beta_deg,cd,cl,cq\n\
                    0.5,1e6,0,0,0.3,0,0\n1.0,1e6,0,0,0.4,0,0\n";
        AeroTable::read_csv(good.as_bytes(), "t.csv").unwrap();
        let bad = good.replace("1.0,1e6,0,0,0.4", "1.0,1e6,0,0,abc");
        let e = AeroTable::read_csv(bad.as_bytes(), "t.csv").unwrap_err();
        assert!(matches!(e, AeroError::Import { line: 5, .. }), "{e}");
        let dup = good.replace("1.0,1e6", "0.5,1e6");
        let e = AeroTable::read_csv(dup.as_bytes(), "t.csv").unwrap_err();
        assert!(matches!(e, AeroError::Import { line: 5, .. }), "{e}");
        let holes = format!("{good}0.5,1e6,2,0,0.3,0.1,0\n");
        let e = AeroTable::read_csv(holes.as_bytes(), "t.csv").unwrap_err();
        assert!(e.to_string().contains("grid not complete"), "{e}");
    }
}
