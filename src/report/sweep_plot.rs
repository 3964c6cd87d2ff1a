//! A sweep's figure: a histogram of each metric over its runs, failed runs stacked in red.
//! Drawn from the run table alone, so a merge of shards draws the same figure.

use super::plot::{register_font, svg_to_png, FONT, SVG_FONTS};
use crate::models::ModelKind;
use crate::sweep::{RunRecord, METRIC_NAMES};
use crate::text::escape_controls;
use plotters::prelude::*;

/// Size of the histogram figure, pixels.
pub const HISTOGRAM_SIZE: (u32, u32) = (1400, 1100);
const BINS: usize = 30;
const OK: RGBColor = RGBColor(70, 120, 180);
const FAILED: RGBColor = RGBColor(210, 40, 40);

/// The histograms of `model`'s rows as SVG text.
pub fn histograms_svg(title: &str, model: ModelKind, rows: &[RunRecord]) -> Result<String, String> {
    register_font()?;
    let mine: Vec<&RunRecord> = rows.iter().filter(|r| r.model == model).collect();
    let metrics: Vec<(usize, &str)> = METRIC_NAMES
        .iter()
        .enumerate()
        .filter(|(j, _)| mine.iter().any(|r| r.metrics.values()[*j].is_finite()))
        .map(|(j, n)| (j, *n))
        .collect();
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, HISTOGRAM_SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let failed = mine.iter().filter(|r| r.failed).count();
        let head = format!(
            "{} — {model}: {} runs, {failed} failed (red)",
            escape_controls(title),
            mine.len()
        );
        let (top, body) = root.split_vertically(60);
        top.draw_text(&head, &(FONT, 24).into_font().color(&BLACK), (20, 18))
            .map_err(|e| e.to_string())?;
        let cols = 3;
        let rows_n = metrics.len().div_ceil(cols).max(1);
        let panels = body.split_evenly((rows_n, cols));
        for (panel, (j, name)) in panels.iter().zip(&metrics) {
            let values: Vec<(f64, bool)> = mine
                .iter()
                .map(|r| (r.metrics.values()[*j], r.failed))
                .filter(|(v, _)| v.is_finite())
                .collect();
            let lo = values.iter().map(|v| v.0).fold(f64::INFINITY, f64::min);
            let hi = values.iter().map(|v| v.0).fold(f64::NEG_INFINITY, f64::max);
            let (lo, hi) = if hi > lo {
                (lo, hi)
            } else {
                (lo - 0.5, lo + 0.5)
            };
            let width = (hi - lo) / BINS as f64;
            let mut ok = [0u32; BINS];
            let mut bad = [0u32; BINS];
            for (v, f) in &values {
                let b = (((v - lo) / width) as usize).min(BINS - 1);
                if *f {
                    bad[b] += 1;
                } else {
                    ok[b] += 1;
                }
            }
            let top_count = (0..BINS).map(|b| ok[b] + bad[b]).max().unwrap_or(1).max(1);
            let mut chart = ChartBuilder::on(panel)
                .caption(format!("{name} ({} runs)", values.len()), (FONT, 18))
                .margin(12)
                .x_label_area_size(30)
                .y_label_area_size(45)
                .build_cartesian_2d(lo..hi, 0u32..(top_count + top_count / 10 + 1))
                .map_err(|e| e.to_string())?;
            chart
                .configure_mesh()
                .disable_x_mesh()
                .x_labels(5)
                .x_label_formatter(&|v| {
                    if *v == 0.0 || (1e-2..1e4).contains(&v.abs()) {
                        format!("{v:.3}")
                    } else {
                        format!("{v:.1e}")
                    }
                })
                .y_labels(5)
                .label_style((FONT, 13))
                .draw()
                .map_err(|e| e.to_string())?;
            for b in 0..BINS {
                let x0 = lo + width * b as f64;
                let x1 = x0 + width;
                if ok[b] > 0 {
                    chart
                        .draw_series(std::iter::once(Rectangle::new(
                            [(x0, 0), (x1, ok[b])],
                            OK.filled(),
                        )))
                        .map_err(|e| e.to_string())?;
                }
                if bad[b] > 0 {
                    chart
                        .draw_series(std::iter::once(Rectangle::new(
                            [(x0, ok[b]), (x1, ok[b] + bad[b])],
                            FAILED.filled(),
                        )))
                        .map_err(|e| e.to_string())?;
                }
            }
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(out.replace(
        &format!("font-family=\"{FONT}\""),
        &format!("font-family=\"{SVG_FONTS}\""),
    ))
}

/// The same as PNG.
pub fn histograms_png(svg: &str) -> Result<Vec<u8>, String> {
    svg_to_png(svg, HISTOGRAM_SIZE)
}
