//! Where a [`Predictor`](super::Predictor) gets the supersonic wave drag of the nose: the
//! injected [`NoseWaveDrag`] source, and the [`NoseFlowStore`] a tabulating source may keep its
//! solutions in.
//!
//! Two sources ship with the crate:
//! - [`SurfaceLawNoseDrag`]: no table, every nose takes the tangent-cone/modified-Newtonian
//!   surface-pressure law (what pointed tips always use). Instant; for tests and quick runs.
//! - [`EulerNoseDrag`](super::EulerNoseDrag): blunt-tipped noses from the `euler` crate's
//!   solutions, tabulated over fineness and Mach nodes, memoised in the value, optionally kept
//!   in a store (module `nose_euler`).

use crate::AeroError;
use crate::geometry::NoseShape;
use crate::pchip;

/// The supersonic wave drag of a nose, as a [`Predictor`](super::Predictor) asks for it once
/// per configuration.
///
/// Implementations are shared between the predictors of a design sweep (`Send + Sync`); a
/// source that solves something keeps what it solved, so a predictor built twice for the same
/// nose costs the solve once.
pub trait NoseWaveDrag: Send + Sync + std::fmt::Debug {
    /// The wave drag table of a nose of shape `shape` and fineness `fineness` (nose length
    /// over base diameter), or `None` to use the surface-pressure law.
    fn supersonic_table(
        &self,
        shape: NoseShape,
        fineness: f64,
    ) -> Result<Option<NoseWaveTable>, AeroError>;
}

/// The surface-pressure law for every nose (no table): the tangent-cone/modified-Newtonian
/// integral that pointed tips use with any source, applied to blunt tips too (where it is
/// 20-85 % high against NASA TR R-100, see the module docs of [`crate::predict`]). Instant and
/// free of any solver: for tests and quick runs.
#[derive(Debug, Clone, Copy, Default)]
pub struct SurfaceLawNoseDrag;

impl NoseWaveDrag for SurfaceLawNoseDrag {
    fn supersonic_table(&self, _: NoseShape, _: f64) -> Result<Option<NoseWaveTable>, AeroError> {
        Ok(None)
    }
}

/// The supersonic wave drag of one nose on its base area at Mach nodes, monotone cubic (PCHIP)
/// in Mach between them; from the nodes of a nose of fineness f_n, and for a nose of fineness
/// f more slender than that through the supersonic similarity rule (see [`Self::wave_drag`]).
#[derive(Debug, Clone, PartialEq)]
pub struct NoseWaveTable {
    mach: Vec<f64>,
    wave_drag: Vec<f64>,
    similarity: f64,
}

impl NoseWaveTable {
    /// A table of `wave_drag[i]` at `mach[i]` (increasing, at least two, all > 1) of the nose
    /// itself (similarity 1) or of a nose `1 / similarity` times as blunt (`similarity` in
    /// (0, 1]: its fineness over the nose's).
    pub fn new(mach: Vec<f64>, wave_drag: Vec<f64>, similarity: f64) -> Result<Self, AeroError> {
        let bad = |reason: String| {
            Err(AeroError::InvalidAxis {
                axis: "nose wave drag Mach",
                reason,
            })
        };
        if mach.len() < 2 || mach.len() != wave_drag.len() {
            return bad(format!(
                "{} Mach nodes and {} values (at least two of each, as many)",
                mach.len(),
                wave_drag.len()
            ));
        }
        if !(mach[0] > 1.0 && mach.windows(2).all(|w| w[0] < w[1])) {
            return bad(format!("{mach:?} not increasing from above 1"));
        }
        if !(wave_drag.iter().all(|v| v.is_finite()) && similarity > 0.0 && similarity <= 1.0) {
            return bad(format!(
                "values {wave_drag:?} not finite or similarity {similarity} outside (0, 1]"
            ));
        }
        Ok(Self {
            mach,
            wave_drag,
            similarity,
        })
    }

    /// The Mach nodes.
    pub fn mach_nodes(&self) -> &[f64] {
        &self.mach
    }

    /// The wave drag at the Mach nodes (of the nose the table was solved for).
    pub fn node_values(&self) -> &[f64] {
        &self.wave_drag
    }

    /// The solved nose's fineness over this nose's: 1 inside the tabulated range, below 1 for
    /// a nose more slender than its end.
    pub fn similarity(&self) -> f64 {
        self.similarity
    }

    /// The last Mach node: above it the predictor scales the surface law to the table's value
    /// there.
    pub fn top_mach(&self) -> f64 {
        self.mach[self.mach.len() - 1]
    }

    /// The wave drag at `mach` (first to last node). With similarity s below 1 (a nose more
    /// slender than the solved one), the supersonic similarity rule for affinely related bodies
    /// (von Karman 1947; linearized theory, where C_D / tau^2 depends only on beta tau,
    /// tau = 1/f): C_D(M, f) = s^2 C_D(M', f_n) with beta' = s beta (M' not below the first
    /// Mach node; checked against the tabulated nodes in `similarity_rule_reproduces_a_node`).
    pub fn wave_drag(&self, mach: f64) -> f64 {
        let s = self.similarity;
        if s >= 1.0 {
            return pchip::interpolate_1d(&self.mach, &self.wave_drag, mach);
        }
        let beta = s * (mach * mach - 1.0).max(0.0).sqrt();
        let similar_mach = (1.0 + beta * beta).sqrt().max(self.mach[0]);
        s * s * pchip::interpolate_1d(&self.mach, &self.wave_drag, similar_mach)
    }
}

/// The identity of one tabulated node in a [`NoseFlowStore`].
#[derive(Debug, Clone, PartialEq)]
pub struct NoseFlowKey {
    /// The solver and tabulation it was solved with: `euler::REVISION` and a hash of the
    /// solver options and the Mach nodes (letters, digits and `-` only).
    pub fingerprint: String,
    /// The nose shape.
    pub shape: NoseShape,
    /// The fineness node index k (fineness 3 * 2^(k/4)).
    pub node: i32,
    /// The node's fineness L/d.
    pub fineness: f64,
}

impl NoseFlowKey {
    /// A name unique to the fingerprint, the shape (kind and parameter, bit-exact) and the
    /// node, made of letters, digits and `-` (usable as a file name).
    pub fn id(&self) -> String {
        let (kind, param) = shape_key(self.shape);
        format!("{}-{kind}-{param:016x}-k{}", self.fingerprint, self.node)
    }
}

/// One tabulated node: the wave drag on the base area at each Mach number.
#[derive(Debug, Clone, PartialEq)]
pub struct NoseFlowNode {
    /// The Mach numbers.
    pub mach: Vec<f64>,
    /// The wave drag at each, on the nose base area.
    pub wave_drag: Vec<f64>,
}

/// Where a tabulating source keeps solved nodes between its own lifetime and the next (the
/// `srocket` binary keeps one small file per node). A node that does not load (absent,
/// unreadable, or not matching the source's Mach nodes) is solved again and saved.
pub trait NoseFlowStore: Send + Sync + std::fmt::Debug {
    /// The node stored under `key`, if any.
    fn load(&self, key: &NoseFlowKey) -> Option<NoseFlowNode>;
    /// Stores `node` under `key`, best effort: a store that cannot write is no error (the node
    /// is solved again next time).
    fn save(&self, key: &NoseFlowKey, node: &NoseFlowNode);
}

/// A hashable identity of the nose shape (its kind and parameter).
pub(crate) type ShapeKey = (u8, u64);

pub(crate) fn shape_key(shape: NoseShape) -> ShapeKey {
    match shape {
        NoseShape::Parabolic { k } => (0, k.to_bits()),
        NoseShape::Power { n } => (1, n.to_bits()),
        NoseShape::Cone => (2, 0),
        NoseShape::TangentOgive => (3, 0),
        NoseShape::Haack { c } => (4, c.to_bits()),
        NoseShape::Ellipsoid => (5, 0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_are_checked_and_interpolate_through_their_nodes() {
        let mach = vec![1.1, 2.0, 4.0];
        let t = NoseWaveTable::new(mach.clone(), vec![0.3, 0.2, 0.1], 1.0).unwrap();
        for (m, v) in mach.iter().zip([0.3, 0.2, 0.1]) {
            assert!((t.wave_drag(*m) - v).abs() < 1e-15, "M {m}");
        }
        assert_eq!(t.top_mach(), 4.0);
        assert!(NoseWaveTable::new(vec![1.1], vec![0.3], 1.0).is_err());
        assert!(NoseWaveTable::new(vec![2.0, 1.1], vec![0.3, 0.2], 1.0).is_err());
        assert!(NoseWaveTable::new(mach.clone(), vec![0.3, f64::NAN, 0.1], 1.0).is_err());
        assert!(NoseWaveTable::new(mach, vec![0.3, 0.2, 0.1], 0.0).is_err());
    }

    #[test]
    fn keys_differ_by_fingerprint_shape_and_node() {
        let key = |fingerprint: &str, n: f64, node: i32| NoseFlowKey {
            fingerprint: fingerprint.into(),
            shape: NoseShape::Power { n },
            node,
            fineness: 3.0,
        };
        let a = key("e1-00", 0.5, 0).id();
        assert!(
            a.chars().all(|c| c.is_ascii_alphanumeric() || c == '-'),
            "{a}"
        );
        assert_ne!(a, key("e1-01", 0.5, 0).id());
        assert_ne!(a, key("e1-00", 0.5000001, 0).id());
        assert_ne!(a, key("e1-00", 0.5, 1).id());
        assert_ne!(a, key("e1-00", 0.5, -1).id());
    }
}
