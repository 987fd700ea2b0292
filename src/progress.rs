//! Progress bars on standard error (hidden when quiet or not a terminal).

use indicatif::{ProgressBar, ProgressStyle};

/// A bar of `len` steps named `what`, or a hidden one when `quiet`.
pub fn bar(len: u64, quiet: bool, what: &str) -> ProgressBar {
    if quiet {
        return ProgressBar::hidden();
    }
    // Draws on stderr only when it is a terminal (indicatif hides itself otherwise).
    let bar = ProgressBar::new(len);
    bar.set_style(
        ProgressStyle::with_template("{prefix:>7} [{bar:40}] {pos}/{len} {elapsed}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar.set_prefix(what.to_string());
    bar
}
