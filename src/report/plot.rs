//! Four-panel figures like the paper's: roll, pitch and yaw in degrees and elevation in metres
//! against time, one line per model. Text is drawn with the embedded DejaVu Sans font, so the
//! PNG renders on a machine with no system fonts.

use crate::models::ModelKind;
use crate::sim::Trajectory;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::sync::Once;

/// Figure size, pixels.
pub const FIGURE_SIZE: (u32, u32) = (1400, 1000);
const SIZE: (u32, u32) = FIGURE_SIZE;

/// What a figure shows.
#[derive(Debug, Clone, Copy)]
pub struct Figure<'a> {
    /// Title: scenario name and description.
    pub title: &'a str,
    /// Time axis end, s.
    pub duration_s: f64,
    /// One line per model (a decimated copy is enough).
    pub trajectories: &'a [Trajectory],
}

const FONT: &str = "sans-serif";

fn register_font() -> Result<(), String> {
    static ONCE: Once = Once::new();
    let mut result = Ok(());
    ONCE.call_once(|| {
        result = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular())
            .map_err(|_| "the embedded DejaVu Sans font did not load".to_string());
    });
    result
}

fn color(kind: ModelKind) -> RGBColor {
    match kind {
        ModelKind::Rapier => RGBColor(230, 120, 20),
        ModelKind::Full => RGBColor(20, 20, 20),
        ModelKind::Nonlinear => RGBColor(30, 110, 220),
        ModelKind::Linear => RGBColor(200, 30, 60),
    }
}

/// (panel title, y label, value of a sample).
type Panel = (&'static str, &'static str, fn(&crate::frames::State) -> f64);

const PANELS: [Panel; 4] = [
    ("Roll φ", "roll (deg)", |s| {
        s.attitude.roll_rad.to_degrees()
    }),
    ("Pitch θ", "pitch (deg)", |s| {
        s.attitude.pitch_rad.to_degrees()
    }),
    ("Yaw ψ", "yaw (deg)", |s| s.attitude.yaw_rad.to_degrees()),
    ("Elevation z", "elevation (m)", |s| s.position_earth_m.z),
];

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, fig: &Figure<'_>) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| err.to_string();
    root.fill(&WHITE).map_err(e)?;
    let title = crate::text::escape_controls(fig.title);
    let root = root.titled(&title, (FONT, 26)).map_err(e)?;
    let t_end = if fig.duration_s.is_finite() && fig.duration_s > 0.0 {
        fig.duration_s
    } else {
        1.0
    };
    let x_decimals = if t_end <= 5.0 { 1 } else { 0 };
    for (area, (panel_title, y_label, value)) in root.split_evenly((2, 2)).into_iter().zip(PANELS) {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for t in fig.trajectories {
            for s in &t.samples {
                let v = value(&s.state);
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
        // A range plotters cannot divide into ticks (none, or past ±1e150, where the span
        // overflows): a unit range, the values off the figure.
        if !(lo.is_finite() && hi.is_finite() && lo.abs().max(hi.abs()) < 1e150) {
            lo = -1.0;
            hi = 1.0;
        }
        // A flat line (say roll in a pitch experiment, moving by 1e-12 deg) gets a span of
        // ±0.5 so that rounding noise is not blown up to fill the panel.
        if hi - lo < 1e-6 {
            let mid = 0.5 * (hi + lo);
            lo = mid - 0.5;
            hi = mid + 0.5;
        }
        let pad = (hi - lo) * 0.08;
        let span = hi - lo + 2.0 * pad;
        let decimals = (-(span / 5.0).log10().floor()).max(0.0) as usize + 1;
        let mut chart = ChartBuilder::on(&area)
            .caption(panel_title, (FONT, 22))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..t_end, (lo - pad)..(hi + pad))
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc("t (s)")
            .y_desc(y_label)
            .x_label_formatter(&|t| format!("{t:.x_decimals$}"))
            .y_label_formatter(&|v| format!("{v:.decimals$}"))
            .light_line_style(RGBColor(238, 238, 238))
            .label_style((FONT, 15))
            .axis_desc_style((FONT, 17))
            .draw()
            .map_err(e)?;
        for t in fig.trajectories {
            let c = color(t.model);
            // Models that agree overlap exactly: draw the later ones thinner, linear dashed.
            // (Thin strokes: the bitmap backend joins thick segments with unlimited miters,
            // which draw long spikes at sharp corners such as a touch-down transient.)
            let width = match t.model {
                ModelKind::Rapier => 3,
                ModelKind::Full => 2,
                _ => 1,
            };
            let points: Vec<(f64, f64)> =
                t.samples.iter().map(|s| (s.t_s, value(&s.state))).collect();
            let style = c.stroke_width(width);
            let series = if t.model == ModelKind::Linear {
                chart.draw_series(DashedLineSeries::new(points, 10, 6, style))
            } else {
                chart.draw_series(LineSeries::new(points, style))
            };
            series
                .map_err(e)?
                .label(t.model.name())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3))
                });
        }
        if panel_title.starts_with("Elevation") {
            // Touch-down markers: where a model with a ground first touched it (after t = 0).
            for t in fig.trajectories {
                let Some(td) = t
                    .contact
                    .and_then(|c| c.touchdown_t_s)
                    .filter(|td| *td > 0.0)
                else {
                    continue;
                };
                let c = color(t.model);
                chart
                    .draw_series(DashedLineSeries::new(
                        vec![(td, lo), (td, hi)],
                        6,
                        4,
                        c.mix(0.8).stroke_width(2),
                    ))
                    .map_err(e)?;
                // Label on the side of the marker with room for it.
                let (anchor, label) = if td > 0.6 * t_end {
                    (HPos::Right, format!("touch-down {td:.3} s ({}) ", t.model))
                } else {
                    (HPos::Left, format!(" touch-down {td:.3} s ({})", t.model))
                };
                let style = (FONT, 14)
                    .into_font()
                    .color(&c)
                    .pos(Pos::new(anchor, VPos::Center));
                chart
                    .draw_series(std::iter::once(Text::new(
                        label,
                        (td, 0.5 * (lo + hi)),
                        style,
                    )))
                    .map_err(e)?;
            }
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font((FONT, 15))
            .position(SeriesLabelPosition::UpperLeft)
            .draw()
            .map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}

/// The figure as SVG text.
pub fn svg(fig: &Figure<'_>) -> Result<String, String> {
    register_font()?;
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, SIZE).into_drawing_area();
        draw(root, fig)?;
    }
    Ok(out)
}

/// The figure as PNG bytes.
pub fn png(fig: &Figure<'_>) -> Result<Vec<u8>, String> {
    register_font()?;
    let (w, h) = SIZE;
    let mut rgb = vec![0u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, SIZE).into_drawing_area();
        draw(root, fig)?;
    }
    let mut bytes = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut bytes, w, h);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
        writer.write_image_data(&rgb).map_err(|e| e.to_string())?;
    }
    Ok(bytes)
}
