//! The figure of a world of several vehicles: the tracks from above, each vehicle's
//! elevation, and the minimum separation between any two against time; a colour per vehicle,
//! a line style per model.

use super::plot::{padded_range, svg_of, svg_to_png, wrap, FONT, PALETTE};
use crate::models::ModelKind;
use crate::sim::Sample;
use crate::text::escape_controls;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

/// The world figure's size, pixels.
pub const WORLD_FIGURE_SIZE: (u32, u32) = (1400, 1000);

/// What a world figure shows.
#[derive(Debug, Clone, Copy)]
pub struct WorldFigure<'a> {
    /// Title: scenario name and description.
    pub title: &'a str,
    /// Time axis end, s.
    pub duration_s: f64,
    /// The vehicles' names, in the world's order.
    pub vehicles: &'a [String],
    /// Per model, each vehicle's samples (a decimated copy), in the world's order.
    pub tracks: &'a [(ModelKind, Vec<Vec<Sample>>)],
}

/// The first model solid, the others dashed with shorter and shorter dashes.
fn dash(model_index: usize) -> Option<(u32, u32)> {
    match model_index {
        0 => None,
        1 => Some((10, 6)),
        2 => Some((4, 4)),
        _ => Some((2, 4)),
    }
}

/// The smallest distance between two vehicles at each sample index of one model.
fn separation(tracks: &[Vec<Sample>]) -> Vec<(f64, f64)> {
    let n = tracks.iter().map(Vec::len).min().unwrap_or(0);
    if tracks.len() < 2 {
        return Vec::new();
    }
    (0..n)
        .map(|k| {
            let mut best = f64::INFINITY;
            for a in 0..tracks.len() {
                for b in a + 1..tracks.len() {
                    let d = (tracks[a][k].state.position_earth_m
                        - tracks[b][k].state.position_earth_m)
                        .norm();
                    best = best.min(d);
                }
            }
            (tracks[0][k].t_s, best)
        })
        .collect()
}

/// At most this many vehicles' pairs are searched for the separation panel (the summary's
/// figure is exact for any number: it comes from every sample, not from this figure).
const SEPARATION_PANEL_VEHICLES: usize = 64;

fn line<DB: DrawingBackend, X, Y>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<X, Y>>,
    points: Vec<(f64, f64)>,
    colour: RGBColor,
    model_index: usize,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let style = colour.stroke_width(if model_index == 0 { 2 } else { 1 });
    match dash(model_index) {
        None => chart.draw_series(LineSeries::new(points, style))?,
        Some((on, off)) => chart.draw_series(DashedLineSeries::new(points, on, off, style))?,
    };
    Ok(())
}

/// A chart of f64 against f64.
type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A panel of `area`: its caption, axes from `x` and `y`, and their descriptions.
fn panel<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    caption: &str,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    descs: (&str, &str),
) -> Result<Chart<'a, DB>, DrawingAreaErrorKind<DB::ErrorType>> {
    let mut chart = ChartBuilder::on(area)
        .caption(caption, (FONT, 20))
        .margin(14)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x, y)?;
    chart
        .configure_mesh()
        .x_desc(descs.0)
        .y_desc(descs.1)
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 16))
        .light_line_style(RGBColor(238, 238, 238))
        .draw()?;
    Ok(chart)
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    fig: &WorldFigure<'_>,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| err.to_string();
    root.fill(&WHITE).map_err(e)?;
    let title_font: TextStyle =
        FontDesc::new(FontFamily::Name(FONT), 22.0, FontStyle::Normal).into();
    let lines = wrap(
        &root,
        &escape_controls(fig.title),
        &title_font,
        WORLD_FIGURE_SIZE.0 - 60,
    );
    let mut y = 10;
    for line in lines.iter().take(2) {
        root.draw_text(line, &title_font.color(&BLACK), (30, y))
            .map_err(e)?;
        y += 28;
    }
    // The legend: vehicles by colour, models by line style.
    let font: TextStyle = FontDesc::new(FontFamily::Name(FONT), 15.0, FontStyle::Normal).into();
    let mut x = 30;
    let y = y + 8;
    for (i, name) in fig.vehicles.iter().enumerate().take(20) {
        let c = PALETTE[i % PALETTE.len()];
        root.draw(&Rectangle::new([(x, y + 3), (x + 14, y + 15)], c.filled()))
            .map_err(e)?;
        root.draw_text(name, &font.color(&BLACK), (x + 20, y + 1))
            .map_err(e)?;
        let (tw, _) = root.estimate_text_size(name, &font).map_err(e)?;
        x += 20 + tw as i32 + 18;
    }
    if fig.vehicles.len() > 20 {
        root.draw_text(
            &format!("... {} vehicles", fig.vehicles.len()),
            &font.color(&BLACK),
            (x, y + 1),
        )
        .map_err(e)?;
    }
    let mut x = 30;
    let y = y + 24;
    for (m, (model, _)) in fig.tracks.iter().enumerate() {
        let style = BLACK.stroke_width(2);
        match dash(m) {
            None => root
                .draw(&PathElement::new(vec![(x, y + 8), (x + 30, y + 8)], style))
                .map_err(e)?,
            Some((on, _)) => {
                let mut s = x;
                while s < x + 30 {
                    root.draw(&PathElement::new(
                        vec![(s, y + 8), ((s + on as i32).min(x + 30), y + 8)],
                        style,
                    ))
                    .map_err(e)?;
                    s += on as i32 + 5;
                }
            }
        }
        root.draw_text(model.name(), &font.color(&BLACK), (x + 38, y + 1))
            .map_err(e)?;
        x += 120;
    }
    let body = root.margin(y + 30, 0, 0, 0);
    let (left, right) = body.split_horizontally(body.dim_in_pixel().0 as i32 / 2);
    let (top, bottom) = right.split_vertically(right.dim_in_pixel().1 as i32 / 2);
    let all = || fig.tracks.iter().flat_map(|(_, v)| v.iter().flatten());
    let range = |f: &dyn Fn(&Sample) -> f64| {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for s in all() {
            let v = f(s);
            if v.is_finite() {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
        (lo, hi)
    };
    // From above, x and y to one scale.
    let (x0, x1) = range(&|s| s.state.position_earth_m.x);
    let (y0, y1) = range(&|s| s.state.position_earth_m.y);
    let half = 0.5 * ((x1 - x0).max(y1 - y0)).max(0.2) * 1.1;
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let (cx, cy) = if cx.is_finite() && cy.is_finite() {
        (cx, cy)
    } else {
        (0.0, 0.0)
    };
    let mut chart = panel(
        &left,
        "From above",
        cx - half..cx + half,
        cy - half..cy + half,
        ("x (m)", "y (m)"),
    )
    .map_err(e)?;
    for (m, (_, tracks)) in fig.tracks.iter().enumerate() {
        for (i, t) in tracks.iter().enumerate() {
            let pts = t
                .iter()
                .map(|s| (s.state.position_earth_m.x, s.state.position_earth_m.y))
                .collect();
            line(&mut chart, pts, PALETTE[i % PALETTE.len()], m).map_err(e)?;
        }
    }
    let t_end = if fig.duration_s.is_finite() && fig.duration_s > 0.0 {
        fig.duration_s
    } else {
        1.0
    };
    let (z0, z1) = range(&|s| s.state.position_earth_m.z);
    let (z0, z1) = padded_range(z0, z1, 0.08);
    let mut chart =
        panel(&top, "Elevation z", 0.0..t_end, z0..z1, ("t (s)", "z (m)")).map_err(e)?;
    for (m, (_, tracks)) in fig.tracks.iter().enumerate() {
        for (i, t) in tracks.iter().enumerate() {
            let pts = t
                .iter()
                .map(|s| (s.t_s, s.state.position_earth_m.z))
                .collect();
            line(&mut chart, pts, PALETTE[i % PALETTE.len()], m).map_err(e)?;
        }
    }
    let seps: Vec<Vec<(f64, f64)>> = fig
        .tracks
        .iter()
        .map(|(_, t)| separation(&t[..t.len().min(SEPARATION_PANEL_VEHICLES)]))
        .collect();
    let (s0, s1) = seps
        .iter()
        .flatten()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, d)| {
            (lo.min(*d), hi.max(*d))
        });
    let (s0, s1) = padded_range(s0.min(0.0), s1, 0.08);
    let mut chart = panel(
        &bottom,
        "Minimum separation between two vehicles",
        0.0..t_end,
        s0..s1,
        ("t (s)", "distance (m)"),
    )
    .map_err(e)?;
    for (m, sep) in seps.into_iter().enumerate() {
        line(&mut chart, sep, BLACK, m).map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}

/// The world figure as SVG text.
pub fn world_svg(fig: &WorldFigure<'_>) -> Result<String, super::FigureError> {
    Ok(svg_of(WORLD_FIGURE_SIZE, |root| draw(root, fig))?)
}

/// The world figure as PNG bytes.
pub fn world_png(fig: &WorldFigure<'_>) -> Result<Vec<u8>, super::FigureError> {
    Ok(svg_to_png(&world_svg(fig)?, WORLD_FIGURE_SIZE)?)
}
