//! One-dimensional root and minimum finding: the one home of these algorithms in srocket.
//!
//! - [`root`]: Brent's zero finder (R. P. Brent, *Algorithms for Minimization without
//!   Derivatives*, Prentice-Hall 1973, ch. 4, procedure `zero`; the ZEROIN formulation of
//!   G. E. Forsythe, M. A. Malcolm and C. B. Moler, *Computer Methods for Mathematical
//!   Computations*, Prentice-Hall 1977, section 7.2), returning the end of the final bracket on a
//!   chosen side of the root, and bisection of a bracket on a monotone predicate.
//! - [`minimize`]: Brent's minimiser (the same book, ch. 5, procedure `localmin`) and its
//!   maximising mirror, and golden-section search (J. Kiefer, "Sequential minimax search for a
//!   maximum", *Proc. AMS* 4, 1953; Brent 1973, section 5.2).
//!
//! Every function also has a `try_` form for fallible functions: the first error ends the search
//! and is returned.
//!
//! ```
//! // The classic cubic of Wallis, x^3 - 2x - 5 = 0, bracketed by [2, 3].
//! let f = |x: f64| x * x * x - 2.0 * x - 5.0;
//! let x = numeric::root::brent_after(f, 2.0, f(2.0), 3.0, f(3.0), 1e-12);
//! assert!((x - 2.094_551_481_542_326_5).abs() < 1e-11);
//!
//! // The maximum of 3 - (x - 1)^2 on [0, 5].
//! let (x, fx) = numeric::minimize::brent_maximize(|x| 3.0 - (x - 1.0).powi(2), 0.0, 5.0, 1e-9);
//! assert!((x - 1.0).abs() < 1e-6 && (fx - 3.0).abs() < 1e-12);
//! ```
#![deny(missing_docs)]

pub mod minimize;
pub mod root;
