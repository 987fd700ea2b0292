//! The problem: a state vector and the right-hand side `f(t, y)`.

use nalgebra::SVector;

/// A state vector of dimension `N`.
pub type Vector<const N: usize> = SVector<f64, N>;

/// The right-hand side of `dy/dt = f(t, y)`.
pub trait OdeSystem<const N: usize> {
    /// Evaluates `f(t, y)`.
    fn rhs(&mut self, t: f64, y: &Vector<N>) -> Vector<N>;
}

impl<F, const N: usize> OdeSystem<N> for F
where
    F: FnMut(f64, &Vector<N>) -> Vector<N>,
{
    fn rhs(&mut self, t: f64, y: &Vector<N>) -> Vector<N> {
        self(t, y)
    }
}
