//! The HLLC approximate Riemann solver (Toro 2009, sec. 10.4-10.6).

use crate::gas::{Cons, GAMMA, Prim};

/// HLLC flux through a face with unit normal n (Toro 2009, sec. 10.4, eqs. 10.38-10.39, with
/// Einfeldt's wave-speed bounds from Roe averages, sec. 10.5.1).
pub(crate) fn hllc(wl: &Prim, wr: &Prim, n: [f64; 2]) -> Cons {
    let (nx, nr) = (n[0], n[1]);
    let (rl, pl) = (wl[0], wl[3]);
    let (rr, pr) = (wr[0], wr[3]);
    let ul = wl[1] * nx + wl[2] * nr;
    let ur = wr[1] * nx + wr[2] * nr;
    let vl = -wl[1] * nr + wl[2] * nx;
    let vr = -wr[1] * nr + wr[2] * nx;
    let kl = 0.5 * (wl[1] * wl[1] + wl[2] * wl[2]);
    let kr = 0.5 * (wr[1] * wr[1] + wr[2] * wr[2]);
    let el = pl / (GAMMA - 1.0) + rl * kl;
    let er = pr / (GAMMA - 1.0) + rr * kr;
    let cl = (GAMMA * pl / rl).sqrt();
    let cr = (GAMMA * pr / rr).sqrt();
    // Roe averages
    let (sl_w, sr_w) = (rl.sqrt(), rr.sqrt());
    let inv = 1.0 / (sl_w + sr_w);
    let u_roe = (sl_w * ul + sr_w * ur) * inv;
    let h_roe = (sl_w * (el + pl) / rl + sr_w * (er + pr) / rr) * inv;
    let v_roe = (sl_w * vl + sr_w * vr) * inv;
    let c_roe = ((GAMMA - 1.0) * (h_roe - 0.5 * (u_roe * u_roe + v_roe * v_roe)))
        .max(1e-12)
        .sqrt();
    let s_l = (ul - cl).min(u_roe - c_roe);
    let s_r = (ur + cr).max(u_roe + c_roe);
    let s_star = (pr - pl + rl * ul * (s_l - ul) - rr * ur * (s_r - ur))
        / (rl * (s_l - ul) - rr * (s_r - ur));

    // flux in the face frame (normal, tangential)
    let phys = |rho: f64, un: f64, ut: f64, p: f64, e: f64| -> [f64; 4] {
        [rho * un, rho * un * un + p, rho * un * ut, un * (e + p)]
    };
    let star = |rho: f64, un: f64, ut: f64, p: f64, e: f64, s: f64| -> [f64; 4] {
        let f = rho * (s - un) / (s - s_star);
        [
            f,
            f * s_star,
            f * ut,
            f * (e / rho + (s_star - un) * (s_star + p / (rho * (s - un)))),
        ]
    };
    let fl = if s_l >= 0.0 {
        phys(rl, ul, vl, pl, el)
    } else if s_r <= 0.0 {
        phys(rr, ur, vr, pr, er)
    } else if s_star >= 0.0 {
        let f = phys(rl, ul, vl, pl, el);
        let us = star(rl, ul, vl, pl, el, s_l);
        let u = [rl, rl * ul, rl * vl, el];
        [
            f[0] + s_l * (us[0] - u[0]),
            f[1] + s_l * (us[1] - u[1]),
            f[2] + s_l * (us[2] - u[2]),
            f[3] + s_l * (us[3] - u[3]),
        ]
    } else {
        let f = phys(rr, ur, vr, pr, er);
        let us = star(rr, ur, vr, pr, er, s_r);
        let u = [rr, rr * ur, rr * vr, er];
        [
            f[0] + s_r * (us[0] - u[0]),
            f[1] + s_r * (us[1] - u[1]),
            f[2] + s_r * (us[2] - u[2]),
            f[3] + s_r * (us[3] - u[3]),
        ]
    };
    // rotate momentum back to (x, r)
    [
        fl[0],
        fl[1] * nx - fl[2] * nr,
        fl[1] * nr + fl[2] * nx,
        fl[3],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gas::to_cons;

    #[test]
    fn hllc_consistent_with_physical_flux() {
        let w = [1.2, 0.7, -0.3, 0.9];
        let n = [0.6, 0.8];
        let f = hllc(&w, &w, n);
        let un = w[1] * n[0] + w[2] * n[1];
        let q = to_cons(&w);
        let exact = [
            q[0] * un,
            q[1] * un + w[3] * n[0],
            q[2] * un + w[3] * n[1],
            (q[3] + w[3]) * un,
        ];
        for k in 0..4 {
            assert!(
                (f[k] - exact[k]).abs() < 1e-12,
                "{k}: {} vs {}",
                f[k],
                exact[k]
            );
        }
    }
}
