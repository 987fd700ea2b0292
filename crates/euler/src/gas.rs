//! The perfect gas (gamma = 1.4): primitive and conservative states and their conversions.

/// Ratio of specific heats.
pub(crate) const GAMMA: f64 = 1.4;

/// Primitive state (rho, u_x, u_r, p).
pub(crate) type Prim = [f64; 4];
/// Conservative state (rho, rho u_x, rho u_r, E) or a flux of it.
pub(crate) type Cons = [f64; 4];

pub(crate) fn to_cons(w: &Prim) -> Cons {
    let [rho, u, v, p] = *w;
    [
        rho,
        rho * u,
        rho * v,
        p / (GAMMA - 1.0) + 0.5 * rho * (u * u + v * v),
    ]
}

pub(crate) fn to_prim(q: &Cons) -> Prim {
    let rho = q[0];
    let u = q[1] / rho;
    let v = q[2] / rho;
    [
        rho,
        u,
        v,
        (GAMMA - 1.0) * (q[3] - 0.5 * rho * (u * u + v * v)),
    ]
}

/// `acc += s f`.
#[inline]
pub(crate) fn add_scaled(acc: &mut Cons, f: &Cons, s: f64) {
    for (a, v) in acc.iter_mut().zip(f) {
        *a += s * v;
    }
}

/// Mirror of a state across a line with unit normal n (normal velocity reversed).
pub(crate) fn mirror(w: &Prim, n: [f64; 2]) -> Prim {
    let un = w[1] * n[0] + w[2] * n[1];
    [w[0], w[1] - 2.0 * un * n[0], w[2] - 2.0 * un * n[1], w[3]]
}

/// Spectral radius (|u_n| + c) A of a face of area `a` and unit normal `n` seen from the
/// primitive state `w` (the local time step's convective bound).
#[inline]
pub(crate) fn spectral_radius(w: &Prim, n: [f64; 2], a: f64) -> f64 {
    ((w[1] * n[0] + w[2] * n[1]).abs() + (GAMMA * w[3] / w[0]).sqrt()) * a
}
