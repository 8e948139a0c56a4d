//! Progress bars for long reads and writes, shown only when stderr is a terminal.

use std::io::IsTerminal;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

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

/// A spinner for work that reports no progress of its own, drawn on stderr once the work
/// has taken a second (and only if stderr is a terminal); cleared when dropped.
pub(crate) struct Spinner {
    bar: Option<(ProgressBar, Arc<Mutex<bool>>)>,
}

impl Spinner {
    /// A spinner labelled `msg`.
    pub(crate) fn new(msg: String) -> Self {
        if !std::io::stderr().is_terminal() {
            return Spinner { bar: None };
        }
        let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
        bar.set_style(
            ProgressStyle::with_template("{spinner} {msg} ({elapsed})")
                .unwrap_or_else(|_| ProgressStyle::default_spinner()),
        );
        bar.set_message(msg);
        // Set when the work is done: the spinner then never shows.
        let done = Arc::new(Mutex::new(false));
        let (b, d) = (bar.clone(), Arc::clone(&done));
        std::thread::spawn(move || {
            std::thread::sleep(Duration::from_secs(1));
            let done = d.lock().unwrap_or_else(|e| e.into_inner());
            if !*done {
                b.set_draw_target(ProgressDrawTarget::stderr());
                b.enable_steady_tick(Duration::from_millis(100));
            }
        });
        Spinner {
            bar: Some((bar, done)),
        }
    }
}

impl Drop for Spinner {
    fn drop(&mut self) {
        if let Some((bar, done)) = &self.bar {
            *done.lock().unwrap_or_else(|e| e.into_inner()) = true;
            bar.finish_and_clear();
        }
    }
}
