//! A sweep's figure: a histogram of each metric over its runs, failed runs stacked in red.
//! Drawn from the run table alone, so a merge of shards draws the same figure.

use super::bands::RunSeries;
use super::record::METRIC_NAMES;
use super::stats::{percentile, ModelTally};
use crate::models::ModelKind;
use crate::report::{padded_range, register_font, svg_to_png, FigureError, FONT, SVG_FONTS};
use crate::text::escape_controls;
use plotters::prelude::*;

/// A tick label: three decimals for ordinary magnitudes, else exponent notation (so that a
/// band of 1e-12 deg is not labelled "0.0" throughout).
fn tick(v: f64) -> String {
    if v == 0.0 || (1e-2..1e4).contains(&v.abs()) {
        format!("{v:.3}")
    } else {
        format!("{v:.1e}")
    }
}

/// A band panel's tick label: as [`tick`], but below 1e-12 it is zero. A tick that should sit
/// at 0 lands there only to rounding (-5.6e-17), and a band panel whose data spans less than
/// 1e-9 is drawn flat, ±0.5 ([`padded_range`]), so no real tick of one is that small.
fn band_tick(v: f64) -> String {
    tick(if v.abs() < 1e-12 { 0.0 } else { v })
}

pub const HISTOGRAM_SIZE: (u32, u32) = (1400, 1100);
const BINS: usize = 30;
const OK: RGBColor = RGBColor(70, 120, 180);
const FAILED: RGBColor = RGBColor(210, 40, 40);

/// The histograms of one model's rows as SVG text.
pub(crate) fn histograms_svg(title: &str, mine: &ModelTally) -> Result<String, FigureError> {
    register_font()?;
    let model = mine.model;
    let metrics: Vec<(usize, &str)> = METRIC_NAMES
        .iter()
        .enumerate()
        .filter(|(j, _)| mine.metrics[*j].iter().any(|v| v.is_finite()))
        .map(|(j, n)| (j, *n))
        .collect();
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, HISTOGRAM_SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let failed = mine.failed.iter().filter(|f| **f).count();
        let head = format!(
            "{} — {model}: {} runs, {failed} failed (red)",
            escape_controls(title),
            mine.rows()
        );
        let (top, body) = root.split_vertically(60);
        top.draw_text(&head, &(FONT, 24).into_font().color(&BLACK), (20, 18))
            .map_err(|e| e.to_string())?;
        let cols = 3;
        let rows_n = metrics.len().div_ceil(cols).max(1);
        let panels = body.split_evenly((rows_n, cols));
        for (panel, (j, name)) in panels.iter().zip(&metrics) {
            let values: Vec<(f64, bool)> = mine.metrics[*j]
                .iter()
                .zip(&mine.failed)
                .map(|(v, f)| (*v, *f))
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
                .x_label_formatter(&|v| tick(*v))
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
pub fn histograms_png(svg: &str) -> Result<Vec<u8>, FigureError> {
    Ok(svg_to_png(svg, HISTOGRAM_SIZE)?)
}

/// Size of the percentile-band figure, pixels.
pub const BANDS_SIZE: (u32, u32) = (1400, 1100);
/// At most this many failed runs are drawn as red lines over the bands.
pub(crate) const FAILED_LINES: usize = 50;

/// What the percentile-band figure draws, gathered from the runs' series (see
/// [`RunSeries`]) by the sweep's writer.
#[derive(Debug, Clone, Default)]
pub(crate) struct Bands {
    /// The time grid: the longest run's sample times (the last of equally long runs), s.
    pub grid_s: Vec<f64>,
    /// Per panel (roll, pitch, yaw, z, x, y), per grid point: p5, p25, p50, p75, p95 over
    /// the runs that reach that point ([`band_quantiles`]).
    pub quantiles: [Vec<[f64; 5]>; 6],
    /// Runs.
    pub runs: usize,
    /// The first [`FAILED_LINES`] failed runs' series, in run order.
    pub failed: Vec<RunSeries>,
}

/// p5, p25, p50, p75 and p95 of one grid point's values over the runs (the finite ones).
pub(crate) fn band_quantiles(values: impl Iterator<Item = f32>) -> [f64; 5] {
    let mut v: Vec<f64> = values.map(f64::from).filter(|x| x.is_finite()).collect();
    v.sort_by(f64::total_cmp);
    [5.0, 25.0, 50.0, 75.0, 95.0].map(|p| percentile(&v, p))
}

/// Percentile bands of the first model's states over time across runs: p5-p95 (light),
/// p25-p75 (darker), the median (line), and up to 50 failed runs in red.
pub(crate) fn bands_svg(
    title: &str,
    model: ModelKind,
    bands: &Bands,
) -> Result<String, FigureError> {
    register_font()?;
    let panels_info = [
        "roll (deg)",
        "pitch (deg)",
        "yaw (deg)",
        "elevation z (m)",
        "x (m)",
        "y (m)",
    ];
    let grid = &bands.grid_s;
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, BANDS_SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let head = format!(
            "{} — {model}: {} runs; p5-p95, p25-p75, median; failed runs in red",
            escape_controls(title),
            bands.runs
        );
        let (top, body) = root.split_vertically(60);
        top.draw_text(&head, &(FONT, 24).into_font().color(&BLACK), (20, 18))
            .map_err(|e| e.to_string())?;
        let panels = body.split_evenly((3, 2));
        for (c, (panel, label)) in panels.iter().zip(panels_info).enumerate() {
            let q = &bands.quantiles[c];
            let t_end = grid.last().copied().unwrap_or(1.0).max(1e-9);
            let lo = q
                .iter()
                .map(|x| x[0])
                .filter(|x| x.is_finite())
                .fold(f64::INFINITY, f64::min);
            let hi = q
                .iter()
                .map(|x| x[4])
                .filter(|x| x.is_finite())
                .fold(f64::NEG_INFINITY, f64::max);
            // A spread of rounding noise (roll of ±1e-14 deg) is drawn as a flat panel.
            let (lo, hi) = padded_range(lo, hi, 0.05);
            let mut chart = ChartBuilder::on(panel)
                .caption(label, (FONT, 18))
                .margin(12)
                .x_label_area_size(30)
                .y_label_area_size(55)
                .build_cartesian_2d(0.0..t_end, lo..hi)
                .map_err(|e| e.to_string())?;
            chart
                .configure_mesh()
                .x_desc("t (s)")
                .x_labels(6)
                .y_labels(6)
                .y_label_formatter(&|v| band_tick(*v))
                .label_style((FONT, 13))
                .draw()
                .map_err(|e| e.to_string())?;
            for (a, b, shade) in [(0usize, 4usize, 0.18), (1, 3, 0.38)] {
                let mut poly: Vec<(f64, f64)> =
                    grid.iter().zip(q).map(|(t, x)| (*t, x[a])).collect();
                poly.extend(grid.iter().zip(q).rev().map(|(t, x)| (*t, x[b])));
                chart
                    .draw_series(std::iter::once(Polygon::new(poly, OK.mix(shade).filled())))
                    .map_err(|e| e.to_string())?;
            }
            chart
                .draw_series(LineSeries::new(
                    grid.iter().zip(q).map(|(t, x)| (*t, x[2])),
                    OK.stroke_width(2),
                ))
                .map_err(|e| e.to_string())?;
            for s in &bands.failed {
                chart
                    .draw_series(LineSeries::new(
                        s.times_s
                            .iter()
                            .zip(&s.values)
                            .map(|(t, v)| (*t, f64::from(v[c]).clamp(lo, hi))),
                        FAILED.mix(0.6).stroke_width(1),
                    ))
                    .map_err(|e| e.to_string())?;
            }
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(out.replace(
        &format!("font-family=\"{FONT}\""),
        &format!("font-family=\"{SVG_FONTS}\""),
    ))
}

/// The bands as PNG.
pub fn bands_png(svg: &str) -> Result<Vec<u8>, FigureError> {
    Ok(svg_to_png(svg, BANDS_SIZE)?)
}
