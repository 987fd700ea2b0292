//! Validation against the Arcas-type sounding rocket model of NASA TN D-4013 (Ferris 1967,
//! M 0.6-1.2) and TN D-4014 (Babb and Fuller 1967, M 1.5-4.63), digitised data in
//! data/validation/arcas_wind_tunnel.csv (two digitisations A and B; see its header).
//!
//! Tolerances (issue 4, not tuned): zero-lift drag within +-15 % for 0.6 <= M <= 0.8 and
//! 1.5 <= M <= 4.63; inside the band spanned by the two digitisations widened by 10 % for
//! 0.9 <= M <= 1.2; C_N_alpha within +-25 %. Tunnel Reynolds number 9.8e6 per metre.
//!
//! Like with like: the values at M <= 1.2 come from TN D-4013, whose values are base-corrected,
//! so both digitisations there are compared with the predicted forebody axial force (total minus
//! base drag); at M >= 1.5 (TN D-4014) the values include the base axial force and are compared
//! with the predicted total. (Digitisation B lies below A at M 0.6-0.8, so it cannot include a
//! base drag that A lacks: B is read as base-corrected too. Niskanen's text, sec. 6.4, plots B
//! against OpenRocket's C_A without saying whether either includes the base; but B at M 0.6,
//! 0.263, is barely above the predicted skin friction alone, 0.253, which leaves no room for a
//! base drag of about 0.07.) In the transonic band the forebody prediction must fall inside
//! [0.9 min(A, B), 1.1 max(A, B)].

mod common;

use aero::predict::{Predictor, SurfaceLawNoseDrag};

const RE_PER_M: f64 = 9.8e6;

struct Row {
    mach: f64,
    ca0_a: f64,
    mach_b: Option<f64>,
    cd_b: Option<f64>,
    cna_per_deg: f64,
    cna_per_rad_b: Option<f64>,
}

fn rows() -> Vec<Row> {
    common::read_csv("arcas_wind_tunnel.csv")
        .iter()
        .map(|r| Row {
            mach: common::num(&r[0]).unwrap(),
            ca0_a: common::num(&r[1]).unwrap(),
            mach_b: common::num(&r[2]),
            cd_b: common::num(&r[3]),
            cna_per_deg: common::num(&r[4]).unwrap(),
            cna_per_rad_b: r.get(6).and_then(|c| common::num(c)),
        })
        .collect()
}

fn predictor() -> (Predictor, f64) {
    let config = common::arcas();
    let re = RE_PER_M * config.reference_length_m();
    (Predictor::new(&config, &SurfaceLawNoseDrag).unwrap(), re)
}

/// Predicted value comparable with the data at `mach`: the forebody axial force (no base drag)
/// for TN D-4013 (M <= 1.2, base-corrected), the total for TN D-4014 (M >= 1.5).
fn comparable(p: &Predictor, re: f64, mach: f64) -> f64 {
    let a = p.axial_breakdown(mach, re);
    println!(
        "M {mach:.3}: friction {:.3} nose {:.3} base {:.3} boattail {:.3} fins {:.3} | forebody {:.3} total {:.3}",
        a.friction,
        a.nose_pressure,
        a.base,
        a.boattail,
        a.fin_pressure,
        a.forebody(),
        a.total()
    );
    if mach <= 1.2 { a.forebody() } else { a.total() }
}

/// Both digitisations within +-15 % in `range`.
fn check_within_15_percent(range: std::ops::RangeInclusive<f64>) {
    let (p, re) = predictor();
    let tol = 0.15;
    let mut failures = Vec::new();
    let mut checked = 0;
    for row in rows().iter().filter(|r| range.contains(&r.mach)) {
        let mut points = vec![("A", row.mach, row.ca0_a)];
        if let (Some(mb), Some(cd)) = (row.mach_b, row.cd_b) {
            points.push(("B", mb, cd));
        }
        for (which, mach, data) in points {
            let pred = comparable(&p, re, mach);
            let err = (pred - data) / data;
            println!(
                "  {which}: data {data:.3}, predicted {pred:.3} ({:+.1} %)",
                100.0 * err
            );
            checked += 1;
            if err.abs() > tol {
                failures.push(format!(
                    "M {mach}: {which} expected {data:.3}, predicted {pred:.3} ({:+.1} %, threshold 15 %)",
                    100.0 * err
                ));
            }
        }
    }
    assert!(checked >= 2, "no data in {range:?}");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn validate_arcas_subsonic_drag() {
    check_within_15_percent(0.6..=0.8);
}

#[test]
fn validate_arcas_supersonic_drag() {
    check_within_15_percent(1.5..=4.63);
}

/// Transonic band: all four points inside (M 0.9/0.95/1.0/1.2: forebody 0.346/0.393/0.649/0.554
/// in [0.306, 0.452], [0.378, 0.613], [0.495, 0.781], [0.531, 0.712]).
///
/// History: with the boattail from base pressure alone (Niskanen sec. 3.4.3) the forebody was
/// 0.300/0.334/0.385/0.477 at M 0.9/0.95/1.0/1.2. McCoy's transonic and supersonic boattail drag
/// (MC DRAG, BRL ARBRL-TR-02293, 1981; module `predict::boattail`) raises the boattail term to
/// 0.26 at M 1.0 (from 0.05) and 0.096 at M 1.2 (McCoy's two branches faired over M 1.19-1.21),
/// which brought M 1.0 into the band (0.594) and M 1.2 to 0.512 (lower edge 0.531), with M 0.9
/// and 0.95 still short (0.300/0.334 against 0.306/0.378).
///
/// The fin transonic drag rise after Korn and Lock (see the module docs of `predict`): the
/// Arcas fin section (t/c 5.3 % on the mean aerodynamic chord, mid-chord sweep 16 deg) has
/// Korn's M_DD = 0.87/cos L - (t/c)/cos^2 L = 0.85 and M_crit = M_DD - 0.108 = 0.74; Lock's drag
/// creep from there, faired into Ackeret's wave drag at the normal Mach 1.15 (M 1.197), raises
/// the fin pressure drag at M 0.9/0.95/1.0 from 0.001/0.017/0.045 to 0.046/0.074/0.098 and the
/// forebody to 0.345/0.391/0.646; the M 0.8 point moves by +0.002. M 1.2 is above the fairing
/// (Ackeret, 0.111) and stayed at 0.512.
///
/// M 1.2 (now friction 0.236, nose 0.070, boattail 0.132, fins 0.117; base 0.126 excluded):
/// - (a) McCoy's boattail, supersonic branch. MC DRAG switches to it above M 1.1 and tabulates
///   at M 1.1 and 1.2 there, so srocket fairs the two branches over M 1.1-1.2 (0.512 -> 0.514).
///   On this 12.3 deg boattail the branch is 0.098 at M 1.2 and still rising to 0.132 at M 1.35;
///   it crosses zero at M 1.13. srocket's Euler solver on the whole Arcas body (test
///   `verify_boattail`) shows the inviscid boattail drag falling monotonically instead (0.187 at
///   M 1.2, 0.134 at 1.5, 0.091 at 2; McCoy within 4-11 % of it at M 1.5-3): the rise is the
///   second-order term's 1/beta^4 growth outside its range. srocket therefore holds the branch
///   at its maximum below the Mach number of that maximum (its non-increasing envelope; no
///   parameter), which gives 0.132 at M 1.2, still 30 % below the inviscid value, and took the
///   forebody from 0.520 to 0.554. Nothing changes at M >= 1.35 (the supersonic points).
/// - (b) Fins of constant thickness. The Arcas fins are a 0.381 cm plate, not a constant t/c:
///   the chord-weighted (t/c)^2 of the Ackeret strip integral is 4.9 % above (t/c_MAC)^2.
///   `common::arcas` models them so (`FinThickness::Constant`): fin term 0.111 -> 0.117,
///   forebody 0.514 -> 0.520 (friction +0.001 from the area-weighted form factor); M 3.96 went
///   from +14.2 % to +14.8 % against digitisation A.
/// - (c) Fin wave drag, transonic. At M 1.2 the mid-chord-normal Mach is 1.154 and the
///   transonic similarity parameter (M_n^2 - 1)/((gamma + 1) M_n^2 tau_n)^(2/3) is 1.05. In
///   linear theory the drag of a double wedge depends on the ridge sweep only (the leading-edge
///   terms of the two facets cancel), so Ackeret on the mid-chord sweep is the right linear
///   value. The normal-plane shock is detached at M 1.2; the attached-shock limit as an upper
///   bound would add 6 % (+0.007). The finite span goes the other way (A = 1.52, the tip Mach
///   cone covers about half of each panel; Spreiter, NACA TN 2726). Not changed.
/// - (d) Nose. McCoy's supersonic head drag for a tangent ogive of fineness 4.72 is 0.063 at
///   M 1.2, below ours (0.070); the Euler solver gives 0.048. Not changed (the tangent-cone law
///   passes the fineness-3 nose data, see `validate_nose_wave_drag`).
/// - (e) Fin-body interference: Hoerner's junction drag is nil for t/c = 0.044 at the root;
///   the fins' overlap with the boattail's expanding flow has no published method.
///
/// Data A (0.59, forebody rising from 0.55 at M 1.0) and B (0.647, falling from 0.71) disagree
/// on the trend between M 1.0 and 1.2; the prediction (0.649 -> 0.554) falls with B.
///
/// Not implemented, estimated: the compressibility of the pressure part of the incompressible
/// form factors (1 + 1/(2 l/d) body, 1 + 2 t/c fins): at M 0.9 about +0.014 at most
/// (Prandtl-Glauert on the 0.011 pressure part), singular at M cos L = 1.
#[test]
fn validate_arcas_transonic_drag_band() {
    let (p, re) = predictor();
    let mut failures = Vec::new();
    for row in rows().iter().filter(|r| (0.9..=1.2).contains(&r.mach)) {
        let cd_b = row.cd_b.unwrap();
        let (lo, hi) = (0.9 * row.ca0_a.min(cd_b), 1.1 * row.ca0_a.max(cd_b));
        let pred = comparable(&p, re, row.mach);
        println!("  band [{lo:.3}, {hi:.3}], predicted forebody {pred:.3}");
        if !(lo..=hi).contains(&pred) {
            failures.push(format!(
                "M {}: predicted forebody {pred:.3} outside the band [{lo:.3}, {hi:.3}] (A {}, B {cd_b})",
                row.mach, row.ca0_a
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// C_N_alpha against digitisation B (column cna_per_rad_b), within +-25 % (issue 4).
///
/// Which digitisation: column A (cna_per_deg, 0.045 /deg at M 0.6) cannot be the slope on the body
/// cross-section: it is a quarter of Barrowman's method by hand for this geometry (nose 2 /rad,
/// fins 4N (s/d)^2 / (1 + sqrt(1 + (2 l_f/(a + b))^2)) = 6.14 /rad times K = 1 + r/(s + r) = 1.35,
/// boattail 2 ((3.72/5.72)^2 - 1) = -1.15 /rad: 9.1 /rad = 0.159 /deg), and it cannot put the centre
/// of pressure at 0.765 l as the same file reports. The OpenRocket technical documentation (Niskanen,
/// sec. 6.4, fig. 6.7(b)) plots the TN D-4013/4014 slope per radian at 12.9 /rad at M 0.6
/// (0.225 /deg), rising to 16.9 at M 1, and states that Barrowman's method (OpenRocket's own curve,
/// 7.8 /rad) is "notably lower than the experimental values", which 0.045 /deg is not. Column B is
/// read from that figure's vector source (marker coordinates), and its drag figure read the same
/// way reproduces the file's cd_b column within 0.001. A is therefore printed, not checked; the
/// ratio B/A runs from 3.5 at M 0.6 to 1.7 at M 3.96, so A is not a unit slip by a constant factor.
///
/// The body above M 1 is the linear supersonic theory of the inclined body of revolution
/// (Tsien 1938; module `predict::linear_body`), held above M 3.0 for this nose (see the
/// `predict` docs): at M 2.96 it gives 2.05 /rad instead of the slender-body 0.85 (nose 2.36,
/// cylinder carry-over +0.06, boattail -0.37 instead of -1.15), and that value held at M 3.96
/// took this point from 5.88 /rad (-25.3 %) to 7.10 /rad (-9.9 %; 7.40 unheld). Now 11 of 11
/// points are within -21.3 % (M 1.0, where the fins' transonic fairing is) to +6.6 %; the fin
/// part is unchanged. Before that change, a tapered-fin tip correction (1 - c_t^2/(2 beta S) instead of
/// Bonney's 1 - 1/(2 A beta)) was examined and not adopted: it is valid only from
/// beta = max(c_t/b, tan L_LE) = 0.58 and raised M 1.2 to about +43 %.
#[test]
fn validate_arcas_normal_force_slope() {
    let (p, _) = predictor();
    let mut failures = Vec::new();
    let mut checked = 0;
    for row in rows() {
        let (Some(mach), Some(data)) = (row.mach_b, row.cna_per_rad_b) else {
            continue;
        };
        let cna = p.normal_force_slope(mach);
        let err = (cna - data) / data;
        println!(
            "M {mach:.3}: C_N_alpha predicted {cna:.2} /rad ({:.4} /deg), data B {data:.2} /rad ({:+.1} %); column A {:.3} /deg",
            cna.to_radians(),
            100.0 * err,
            row.cna_per_deg
        );
        checked += 1;
        if err.abs() > 0.25 {
            failures.push(format!(
                "M {mach}: expected {data:.2} /rad, predicted {cna:.2} /rad ({:+.1} %, threshold 25 %)",
                100.0 * err
            ));
        }
    }
    assert!(checked >= 10, "only {checked} C_N_alpha points");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
