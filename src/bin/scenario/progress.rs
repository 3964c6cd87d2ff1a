//! The progress bar of a long run.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::time::{Duration, Instant};

/// A progress bar on stderr that appears once a run has taken more than a second.
pub(crate) struct Progress {
    enabled: bool,
    started: Instant,
    bar: Option<ProgressBar>,
    name: String,
}

impl Progress {
    pub(crate) fn new(enabled: bool, name: &str) -> Self {
        Self {
            enabled,
            started: Instant::now(),
            bar: None,
            name: name.to_string(),
        }
    }

    pub(crate) fn update(&mut self, fraction: f64) {
        if !self.enabled || self.started.elapsed() < Duration::from_secs(1) {
            return;
        }
        let bar = self.bar.get_or_insert_with(|| {
            let b = ProgressBar::with_draw_target(Some(1000), ProgressDrawTarget::stderr());
            b.set_style(
                ProgressStyle::with_template("{msg} [{bar:40}] {percent:>3}% eta {eta}")
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            b.set_message(self.name.clone());
            b
        });
        bar.set_position((fraction * 1000.0) as u64);
    }

    pub(crate) fn finish(self) {
        if let Some(b) = self.bar {
            b.finish_and_clear();
        }
    }
}
