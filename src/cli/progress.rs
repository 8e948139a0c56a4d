//! Progress bars for long reads and writes, shown only when stderr is a terminal.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressStyle};

use oxvdb::io::{Progress, ProgressFn};

/// A progress bar over the leaves of the grid being read or written.
pub(crate) struct Bar {
    bar: Option<ProgressBar>,
}

impl Bar {
    /// A bar labelled `verb` ("reading", "writing") that names grids by `names`; hidden
    /// unless stderr is a terminal.
    pub(crate) fn new(verb: &'static str, names: Vec<String>) -> (Self, Option<Box<ProgressFn>>) {
        if !std::io::stderr().is_terminal() {
            return (Bar { bar: None }, None);
        }
        let bar = ProgressBar::new(0);
        bar.set_style(
            ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} leaves ({eta})")
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
        let b = bar.clone();
        let callback = move |p: &Progress| {
            if b.length() != Some(p.leaves_total) {
                b.set_length(p.leaves_total);
                let name = names.get(p.grid).map_or("", String::as_str);
                b.set_message(format!("{verb} {name:?} ({}/{})", p.grid + 1, p.grid_count));
            }
            b.set_position(p.leaves_done);
        };
        (Bar { bar: Some(bar) }, Some(Box::new(callback)))
    }
}

impl Drop for Bar {
    fn drop(&mut self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

/// A progress bar over counted steps of work (rows of an image being rendered,
/// iterations of a solver); hidden unless stderr is a terminal. [`CountBar::inc`] may be
/// called from any thread.
pub(crate) struct CountBar {
    bar: Option<ProgressBar>,
}

impl CountBar {
    /// A bar of `total` steps called `unit` ("rows"), labelled `msg`.
    pub(crate) fn new(msg: String, total: u64, unit: &str) -> Self {
        if !std::io::stderr().is_terminal() {
            return CountBar { bar: None };
        }
        let bar = ProgressBar::new(total);
        bar.set_style(
            ProgressStyle::with_template(&format!(
                "{{msg}} [{{bar:30}}] {{pos}}/{{len}} {unit} ({{eta}})"
            ))
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
        );
        bar.set_message(msg);
        CountBar { bar: Some(bar) }
    }

    /// One more step done.
    pub(crate) fn inc(&self) {
        if let Some(b) = &self.bar {
            b.inc(1);
        }
    }
}

impl Drop for CountBar {
    fn drop(&mut self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}
