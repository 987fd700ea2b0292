//! The problem collector of validation: every check records its problem, with the key's place
//! in the text, and validation goes on, so a file's problems are all reported at once.

use super::error::Problem;
use super::ranges::{Bound, Range, Short};
use super::span;

/// Collects problems while a [`super::file::MissionFile`] becomes a [`super::Mission`].
pub(super) struct Validator<'t> {
    /// Places keys in the text (parsed once, however many problems there are).
    locator: span::Locator<'t>,
    /// The problems so far.
    pub problems: Vec<Problem>,
}

impl<'t> Validator<'t> {
    /// A validator of `text`, starting with the problems the reader found.
    pub fn new(text: &'t str, problems: Vec<Problem>) -> Self {
        Self {
            locator: span::Locator::new(text),
            problems,
        }
    }

    /// Records a problem at `key` (located in the text).
    pub fn problem(&mut self, key: &str, message: String) {
        let (line, column) = self.locator.locate(key).unzip();
        self.problems.push(Problem {
            line,
            column,
            key: key.to_string(),
            message,
        });
    }

    /// Checks `value` against `range` and returns it.
    pub fn check(&mut self, key: &str, value: f64, range: &Range) -> f64 {
        if !range.contains(value) {
            self.problem(key, range.refusal(value));
        }
        value
    }

    /// Checks an optional value.
    pub fn check_some(&mut self, key: &str, value: Option<f64>, range: &Range) -> Option<f64> {
        value.map(|v| self.check(key, v, range))
    }

    /// A fin panel count: 0 or [`super::ranges::FIN_COUNT`].
    pub fn count(&mut self, key: &str, n: u32) -> u32 {
        let allowed = super::ranges::FIN_COUNT;
        if n != 0 && !allowed.contains(&n) {
            self.problem(
                key,
                format!(
                    "{n} panels is out of range; allowed: 0 or {} <= value <= {}",
                    allowed.start(),
                    allowed.end()
                ),
            );
        }
        n
    }

    /// Each item of a list checked against `range`.
    pub fn each(&mut self, key: &str, values: &[f64], range: &Range) {
        for (i, &v) in values.iter().enumerate() {
            self.check(&format!("{key}[{i}]"), v, range);
        }
    }

    /// A table axis: not empty, each value in `range`, strictly increasing, and from 0 when
    /// `from_zero`.
    pub fn axis(&mut self, key: &str, values: &[f64], range: &Range, from_zero: bool) {
        if values.is_empty() {
            self.problem(key, "must not be empty".into());
            return;
        }
        self.each(key, values, range);
        if let Some(i) = values.windows(2).position(|w| !(w[1] > w[0])) {
            self.problem(
                key,
                format!(
                    "must increase strictly; value {} at index {} follows {}",
                    Short(values[i + 1]),
                    i + 1,
                    Short(values[i])
                ),
            );
        }
        if from_zero && values[0] != 0.0 {
            self.problem(
                key,
                format!(
                    "must start at 0 (negative angles come from symmetry), not {}",
                    Short(values[0])
                ),
            );
        }
    }

    /// An inclusive grid `min, min + step, ..., <= max` inside `bounds` (at most
    /// [`super::ranges::MAX_GRID_VALUES`] values), empty when its keys are wrong.
    pub fn grid(&mut self, key: &str, g: &super::file::GridFile, bounds: &Range) -> Vec<f64> {
        use Bound::{Closed, Open, Unbounded};
        let unit = bounds.unit;
        let min = self.check(&format!("{key}.min"), g.min, bounds);
        let max = self.check(
            &format!("{key}.max"),
            g.max,
            &Range::new(Closed(min), bounds.hi, unit),
        );
        let step = self.check(
            &format!("{key}.step"),
            g.step,
            &Range::new(Open(0.0), Unbounded, unit),
        );
        if !(min > 0.0 && max >= min && step > 0.0) {
            return Vec::new();
        }
        let n = ((max - min) / step + 1e-9).floor() as usize + 1;
        let most = super::ranges::MAX_GRID_VALUES;
        if n > most {
            self.problem(
                &format!("{key}.step"),
                format!(
                    "{} gives {n} grid values; allowed: at most {most}",
                    Short(step)
                ),
            );
            return Vec::new();
        }
        (0..n).map(|i| min + step * i as f64).collect()
    }
}
