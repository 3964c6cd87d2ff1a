//! The figure of a flight log's prediction: for each compared state, the measured value
//! against time, and each model's prediction at one horizon as a marker at the horizon's end.

use crate::flightlog::{FlightLog, PredictedState, Prediction, Predictor};
use crate::report::plot::{padded_range, svg_of, svg_to_png, FONT, PALETTE};
use crate::text::escape_controls;
use plotters::prelude::*;

/// The prediction figure's size, pixels.
pub const PREDICT_FIGURE_SIZE: (u32, u32) = (1400, 1300);

/// What a prediction figure shows: a panel per compared state (up to 12, the body rates
/// included), the measured series against each model's predictions.
#[derive(Debug, Clone, Copy)]
pub struct PredictFigure<'a> {
    /// Title: the log's name and what was predicted.
    pub title: &'a str,
    /// The log.
    pub log: &'a FlightLog,
    /// Its prediction.
    pub prediction: &'a Prediction,
    /// The horizon drawn, s (one of the prediction's).
    pub horizon_s: f64,
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    fig: &PredictFigure<'_>,
) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
    root.fill(&WHITE).map_err(e)?;
    let (title, body) = root.split_vertically(60);
    title
        .draw(&Text::new(
            escape_controls(fig.title),
            (20, 18),
            (FONT, 22).into_font(),
        ))
        .map_err(e)?;
    let p = fig.prediction;
    // A panel per compared state that the log holds as a column (the geodesic attitude
    // error has no measured series to draw).
    let shown: Vec<usize> = (0..p.compared.len())
        .filter(|j| p.compared[*j] != PredictedState::Attitude)
        .take(12)
        .collect();
    let n = shown.len();
    let cols = if n <= 4 { 2 } else { 3 };
    let rows = n.div_ceil(cols).max(1);
    let panels = body.split_evenly((rows, cols));
    let models: Vec<Predictor> = {
        let mut m: Vec<Predictor> = Vec::new();
        for pt in &p.points {
            if !m.contains(&pt.model) {
                m.push(pt.model);
            }
        }
        m
    };
    let t = fig.log.t_s();
    let (t0, t1) = p
        .points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), q| {
            (a.min(q.t0_s), b.max(q.t0_s + fig.horizon_s))
        });
    for (&j, panel) in shown.iter().zip(panels.iter()) {
        let state = p.compared[j];
        let (unit, scale) = state.report_unit();
        let measured: Vec<(f64, f64)> = fig
            .log
            .column(state.name())
            .map(|c| {
                t.iter()
                    .zip(c)
                    .filter(|(s, v)| **s >= t0 && **s <= t1 && v.is_finite())
                    .map(|(s, v)| (*s, v * scale))
                    .collect()
            })
            .unwrap_or_default();
        let predicted: Vec<(usize, f64, f64)> = p
            .points
            .iter()
            .filter(|q| q.horizon_s == fig.horizon_s)
            .filter_map(|q| {
                let m = models.iter().position(|m| *m == q.model)?;
                let v = q.values.get(j)? * scale;
                v.is_finite().then_some((m, q.t0_s + fig.horizon_s, v))
            })
            .collect();
        let values = measured
            .iter()
            .map(|(_, v)| *v)
            .chain(predicted.iter().map(|(_, _, v)| *v));
        let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
        if !(lo.is_finite() && hi.is_finite() && t1 > t0) {
            continue;
        }
        let (lo, hi) = padded_range(lo, hi, 0.05);
        let mut chart = ChartBuilder::on(panel)
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .caption(format!("{state} ({unit})"), (FONT, 16))
            .build_cartesian_2d(t0..t1, lo..hi)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc("t (s)")
            .label_style((FONT, 12))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(e)?;
        chart
            .draw_series(LineSeries::new(measured, BLACK.stroke_width(2)))
            .map_err(e)?
            .label("measured")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], BLACK.stroke_width(2)));
        for (m, name) in models.iter().enumerate() {
            // A colour per model (tab10), the measurement black.
            let colour = PALETTE[m % PALETTE.len()];
            chart
                .draw_series(
                    predicted
                        .iter()
                        .filter(|(k, _, _)| *k == m)
                        .map(|(_, x, y)| Circle::new((*x, *y), 2, colour.filled())),
                )
                .map_err(e)?
                .label(format!("{name} at +{} s", fig.horizon_s))
                .legend(move |(x, y)| Circle::new((x + 9, y), 3, colour.filled()));
        }
        if j == 0 {
            chart
                .configure_series_labels()
                .label_font((FONT, 12))
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK.mix(0.3))
                .draw()
                .map_err(e)?;
        }
    }
    root.present().map_err(e)
}

/// The prediction figure as SVG text.
pub fn predict_svg(fig: &PredictFigure<'_>) -> Result<String, crate::report::FigureError> {
    Ok(svg_of(PREDICT_FIGURE_SIZE, |root| draw(root, fig))?)
}

/// The prediction figure as PNG bytes.
pub fn predict_png(fig: &PredictFigure<'_>) -> Result<Vec<u8>, crate::report::FigureError> {
    Ok(svg_to_png(&predict_svg(fig)?, PREDICT_FIGURE_SIZE)?)
}
