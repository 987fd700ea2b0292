//! The body as a dense polyline with its arclength (nose, then a cylinder or straight
//! afterbody segments), and the outer boundary of the domain.

use crate::error::EulerError;

/// Polyline of the body (nose then cylinder) with cumulative arclength, base radii.
pub(crate) struct Body {
    pub(crate) x: Vec<f64>,
    pub(crate) r: Vec<f64>,
    pub(crate) s: Vec<f64>,
    pub(crate) s_joint: f64,
    /// Arclength at the end of each segment (nose, then afterbody segments); the first is
    /// `s_joint`, the last the end of the body.
    pub(crate) s_breaks: Vec<f64>,
    /// Whether each segment is a straight conical piece with a radius change (boattail,
    /// flare), which gets extra nodes.
    pub(crate) sloped: Vec<bool>,
}

impl Body {
    pub(crate) fn new(
        profile: &dyn Fn(f64) -> f64,
        length: f64,
        tail: f64,
    ) -> Result<Body, EulerError> {
        const M: usize = 6000;
        let mut x = Vec::with_capacity(M + 2);
        let mut r = Vec::with_capacity(M + 2);
        for k in 0..=M {
            // t^4 sampling resolves r ~ x^(1/4) tips
            let t = k as f64 / M as f64;
            let xi = t.powi(4);
            let rr = if k == 0 { 0.0 } else { profile(xi) };
            if !rr.is_finite() || !(-1e-9..=1.0 + 1e-6).contains(&rr) {
                return Err(EulerError::Profile { xi, r: rr });
            }
            x.push(xi * length);
            r.push(rr.clamp(0.0, 1.0));
        }
        let end = profile(1.0);
        if (end - 1.0).abs() > 1e-6 {
            return Err(EulerError::Profile { xi: 1.0, r: end });
        }
        r[M] = 1.0;
        x.push(length + tail);
        r.push(1.0);
        let mut s = vec![0.0; x.len()];
        for k in 1..x.len() {
            s[k] = s[k - 1] + (x[k] - x[k - 1]).hypot(r[k] - r[k - 1]);
        }
        let s_end = s[s.len() - 1];
        Ok(Body {
            s_joint: s[M],
            s_breaks: vec![s[M], s_end],
            sloped: vec![false, false],
            x,
            r,
            s,
        })
    }

    /// Nose (as in [`Body::new`], without the cylinder) followed by straight segments
    /// `(length, end radius)` in base radii, starting at radius 1.
    pub(crate) fn with_afterbody(
        profile: &dyn Fn(f64) -> f64,
        length: f64,
        afterbody: &[(f64, f64)],
    ) -> Result<Body, EulerError> {
        let mut b = Body::new(profile, length, 0.0)?;
        // drop the zero-length tail point
        b.x.pop();
        b.r.pop();
        b.s.pop();
        b.s_breaks = vec![b.s_joint];
        b.sloped = vec![false];
        for &(dl, r_end) in afterbody {
            if !(dl.is_finite() && dl > 0.0) {
                return Err(EulerError::Options {
                    name: "afterbody segment length",
                    value: dl,
                });
            }
            if !(r_end.is_finite() && r_end > 0.0) {
                return Err(EulerError::Options {
                    name: "afterbody segment end radius",
                    value: r_end,
                });
            }
            let (x0, r0, s0) = (
                *b.x.last().unwrap(),
                *b.r.last().unwrap(),
                *b.s.last().unwrap(),
            );
            b.x.push(x0 + dl);
            b.r.push(r_end);
            let s1 = s0 + dl.hypot(r_end - r0);
            b.s.push(s1);
            b.s_breaks.push(s1);
            b.sloped.push((r_end - r0).abs() > 1e-9);
        }
        Ok(b)
    }

    pub(crate) fn at(&self, s: f64) -> (f64, f64) {
        let k = match self.s.binary_search_by(|v| v.partial_cmp(&s).unwrap()) {
            Ok(k) => return (self.x[k], self.r[k]),
            Err(k) => k.clamp(1, self.s.len() - 1),
        };
        let f = (s - self.s[k - 1]) / (self.s[k] - self.s[k - 1]);
        (
            self.x[k - 1] + f * (self.x[k] - self.x[k - 1]),
            self.r[k - 1] + f * (self.r[k] - self.r[k - 1]),
        )
    }
}

/// Outer boundary: hyperbola x(r) = x0 + c cot^2(b) (sqrt(1 + r^2 tan^2(b) / c^2) - 1)
/// with vertex (x0, 0), vertex radius c and asymptote angle b to the axis.
pub(crate) struct Outer {
    pub(crate) x0: f64,
    pub(crate) c: f64,
    pub(crate) tan_b: f64,
}

impl Outer {
    pub(crate) fn x_of_r(&self, r: f64) -> f64 {
        let t2 = self.tan_b * self.tan_b;
        self.x0 + self.c / t2 * ((1.0 + r * r * t2 / (self.c * self.c)).sqrt() - 1.0)
    }
}
