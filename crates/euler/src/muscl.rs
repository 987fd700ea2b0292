//! Second-order MUSCL reconstruction of the primitive variables in index space with the van
//! Albada limiter (Toro 2009, sec. 13.4 and 14.1; Blazek 2015, sec. 4.3.3).

use crate::gas::Prim;

/// Blazek 2015 sec. 4.3.3), eps for O(1) non-dimensional variables.
#[inline]
fn van_albada(a: f64, b: f64) -> f64 {
    let eps = 1e-8;
    (a * (b * b + eps) + b * (a * a + eps)) / (a * a + b * b + 2.0 * eps)
}

/// MUSCL states at the face between cells `c1` and `c2`, with neighbours `c0` and `c3`.
#[inline]
pub(crate) fn muscl(c0: &Prim, c1: &Prim, c2: &Prim, c3: &Prim) -> (Prim, Prim) {
    let mut l = *c1;
    let mut r = *c2;
    for k in 0..4 {
        l[k] += 0.5 * van_albada(c1[k] - c0[k], c2[k] - c1[k]);
        r[k] -= 0.5 * van_albada(c2[k] - c1[k], c3[k] - c2[k]);
    }
    if l[0] <= 0.0 || l[3] <= 0.0 || r[0] <= 0.0 || r[3] <= 0.0 {
        (*c1, *c2)
    } else {
        (l, r)
    }
}
