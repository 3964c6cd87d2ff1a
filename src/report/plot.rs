//! Figures like the paper's: roll, pitch and yaw in degrees and elevation in metres against
//! time, plus the horizontal position and the throttles, one line per model, with the controller's reference where there
//! is one. The legend and the touch-down times sit in a header above the panels, so they never
//! cover data. The SVG names DejaVu Sans first, with common fallbacks; the PNG is that SVG
//! rasterised by resvg (anti-aliased) with the embedded DejaVu Sans, so it renders the same on
//! a machine with no system fonts.

use crate::models::ModelKind;
use crate::sim::{Sample, Trajectory};
use crate::text::{escape_controls, format_number};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::sync::{Arc, OnceLock};

/// Ten distinct colours (matplotlib's tab10), cycled.
pub(crate) const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Figure size, pixels.
pub const FIGURE_SIZE: (u32, u32) = (1400, 1400);

/// The font plotters measures and draws text with (registered from the embedded DejaVu Sans).
pub(crate) const FONT: &str = "sans-serif";
/// What the SVG asks for instead of plotters' generic name: the font the text was laid out
/// with, then fonts of similar metrics, then the generic family.
pub(crate) const SVG_FONTS: &str = "DejaVu Sans, Verdana, Arial, Helvetica, sans-serif";

/// The controller's reference at one sample time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferencePoint {
    /// Time, s.
    pub t_s: f64,
    /// Horizontal position reference x, y, m.
    pub xy_m: [f64; 2],
    /// Altitude reference, m (`None` while landing, when the controller follows a descent rate).
    pub altitude_m: Option<f64>,
    /// Heading reference, deg.
    pub yaw_deg: f64,
}

/// What a figure shows.
#[derive(Debug, Clone, Copy)]
pub struct Figure<'a> {
    /// Title: scenario name and description (wrapped to the figure's width).
    pub title: &'a str,
    /// Time axis end, s.
    pub duration_s: f64,
    /// One line per model (a decimated copy is enough).
    pub trajectories: &'a [Trajectory],
    /// The controller's reference over time, for closed-loop runs (empty otherwise).
    pub reference: &'a [ReferencePoint],
}

pub(crate) fn register_font() -> Result<(), String> {
    static RESULT: OnceLock<Result<(), String>> = OnceLock::new();
    RESULT
        .get_or_init(|| {
            plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular())
                .map_err(|_| "the embedded DejaVu Sans font did not load".to_string())
        })
        .clone()
}

fn color(kind: ModelKind) -> RGBColor {
    match kind {
        ModelKind::Rapier => RGBColor(230, 120, 20),
        ModelKind::Full => RGBColor(20, 20, 20),
        ModelKind::Nonlinear => RGBColor(30, 110, 220),
        ModelKind::Linear => RGBColor(200, 30, 60),
    }
}

/// Models that agree overlap exactly: the later ones are drawn thinner, linear dashed.
fn width(kind: ModelKind) -> u32 {
    match kind {
        ModelKind::Rapier => 3,
        ModelKind::Full => 2,
        _ => 1,
    }
}

const REFERENCE: RGBColor = RGBColor(120, 120, 120);

/// What one panel plots.
#[derive(Clone, Copy)]
enum Quantity {
    Roll,
    Pitch,
    Yaw,
    Elevation,
    X,
    Y,
    Throttles,
}

impl Quantity {
    fn title(self) -> &'static str {
        match self {
            Quantity::Roll => "Roll φ",
            Quantity::Pitch => "Pitch θ",
            Quantity::Yaw => "Yaw ψ",
            Quantity::Elevation => "Elevation z",
            Quantity::X => "Position x",
            Quantity::Y => "Position y",
            Quantity::Throttles => "Throttles δ1..δ4",
        }
    }

    fn label(self) -> &'static str {
        match self {
            Quantity::Roll => "roll (deg)",
            Quantity::Pitch => "pitch (deg)",
            Quantity::Yaw => "yaw (deg)",
            Quantity::Elevation => "elevation (m)",
            Quantity::X => "x (m)",
            Quantity::Y => "y (m)",
            Quantity::Throttles => "throttle",
        }
    }

    /// The values of a sample: one, or four for the throttles.
    fn values(self, s: &Sample) -> Vec<f64> {
        let a = &s.state.attitude;
        match self {
            Quantity::Roll => vec![a.roll_rad.to_degrees()],
            Quantity::Pitch => vec![a.pitch_rad.to_degrees()],
            Quantity::Yaw => vec![a.yaw_rad.to_degrees()],
            Quantity::Elevation => vec![s.state.position_earth_m.z],
            Quantity::X => vec![s.state.position_earth_m.x],
            Quantity::Y => vec![s.state.position_earth_m.y],
            Quantity::Throttles => s.throttles.to_vec(),
        }
    }

    /// The reference's value, where this quantity has one.
    fn reference(self, r: &ReferencePoint) -> Option<f64> {
        match self {
            Quantity::Yaw => Some(r.yaw_deg),
            Quantity::Elevation => r.altitude_m,
            Quantity::X => Some(r.xy_m[0]),
            Quantity::Y => Some(r.xy_m[1]),
            _ => None,
        }
    }
}

/// How a y axis prints its ticks: `(v - offset) / 10^exp` with `decimals` decimals, and what
/// its description adds ("− 10", "×1e-6").
#[derive(Debug, Clone, Copy, PartialEq)]
struct AxisFormat {
    offset: f64,
    exp: i32,
    decimals: usize,
}

impl AxisFormat {
    /// For an axis from `lo` to `hi` (finite, `hi > lo`), about five ticks.
    fn new(lo: f64, hi: f64) -> Self {
        let span = hi - lo;
        let mid = 0.5 * (lo + hi);
        let magnitude = 10f64.powi(span.log10().floor() as i32 + 1);
        // Values far from zero compared with their spread (10.000003 ± 1e-6 m): ticks relative
        // to a round offset.
        let offset = if mid.abs() > 1e3 * span {
            (mid / magnitude).round() * magnitude
        } else {
            0.0
        };
        let reach = (lo - offset).abs().max((hi - offset).abs());
        // Tiny or huge ticks in a power of ten, the rest plain.
        let exp = if !(1e-3..1e5).contains(&reach) {
            reach.log10().floor() as i32
        } else {
            0
        };
        let step = span / 5.0 / 10f64.powi(exp);
        let decimals = (-(step.log10().floor())).max(0.0) as usize;
        Self {
            offset,
            exp,
            decimals: decimals.min(12),
        }
    }

    fn tick(&self, v: f64) -> String {
        let x = (v - self.offset) / 10f64.powi(self.exp);
        super::summary::fixed(x, self.decimals)
    }

    fn describe(&self, label: &str) -> String {
        let mut s = label.to_string();
        if self.offset != 0.0 {
            let sign = if self.offset > 0.0 { '−' } else { '+' };
            s.push_str(&format!(" {sign} {}", format_number(self.offset.abs())));
        }
        if self.exp != 0 {
            s.push_str(&format!(" (×1e{})", self.exp));
        }
        s
    }
}

/// The y range of a panel: the data (and reference) padded by 8%; a flat line (roll in a
/// pitch experiment, moving by 1e-12 deg) gets ±0.5 so rounding noise is not blown up; a range
/// plotters cannot divide into ticks (none, or past ±1e150) a unit range.
fn y_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    padded_range(lo, hi, 0.08)
}

/// The axis range for data spanning `lo..hi`, padded by `pad` of the span on each side; a
/// span of rounding noise (under 1e-9 of the values, or of 1) is drawn flat, ±0.5 about its
/// middle, so its noise is not blown up; a range plotters cannot divide into ticks (none, or
/// past ±1e150) is a unit range. Shared by the scenario figures and the sweep bands.
pub(crate) fn padded_range(lo: f64, hi: f64, pad: f64) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite() && lo.abs().max(hi.abs()) < 1e150) {
        return (-1.0, 1.0);
    }
    if hi - lo < 1e-9 * lo.abs().max(hi.abs()).max(1.0) {
        let mid = 0.5 * (hi + lo);
        return (mid - 0.5, mid + 0.5);
    }
    let pad = (hi - lo) * pad;
    (lo - pad, hi + pad)
}

/// Greedy word wrap of `text` into lines no wider than `max_px` in `font`.
pub(crate) fn wrap<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    font: &TextStyle<'_>,
    max_px: u32,
) -> Vec<String> {
    let fits = |s: &str| {
        area.estimate_text_size(s, font)
            .map(|(w, _)| w <= max_px)
            .unwrap_or(true)
    };
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let candidate = if line.is_empty() {
            word.to_string()
        } else {
            format!("{line} {word}")
        };
        if fits(&candidate) || line.is_empty() {
            line = candidate;
        } else {
            lines.push(std::mem::take(&mut line));
            line = word.to_string();
        }
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    lines
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, fig: &Figure<'_>) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| err.to_string();
    root.fill(&WHITE).map_err(e)?;
    let (w, _) = FIGURE_SIZE;
    let title_font: TextStyle =
        FontDesc::new(FontFamily::Name(FONT), 24.0, FontStyle::Normal).into();
    let lines = wrap(&root, &escape_controls(fig.title), &title_font, w - 60);
    let mut y = 10;
    for line in &lines {
        let (tw, _) = root.estimate_text_size(line, &title_font).map_err(e)?;
        root.draw_text(
            line,
            &title_font.color(&BLACK),
            ((w as i32 - tw as i32) / 2, y),
        )
        .map_err(e)?;
        y += 30;
    }
    y += 6;
    draw_legend(&root, fig, y).map_err(e)?;
    let header = y + 34;
    let body = root.margin(header, 0, 0, 0);
    let (grid, bottom) = body.split_vertically(body.dim_in_pixel().1 as i32 * 3 / 4);
    let t_end = if fig.duration_s.is_finite() && fig.duration_s > 0.0 {
        fig.duration_s
    } else {
        1.0
    };
    let mut areas = grid.split_evenly((3, 2));
    areas.push(bottom);
    let quantities = [
        Quantity::Roll,
        Quantity::Pitch,
        Quantity::Yaw,
        Quantity::Elevation,
        Quantity::X,
        Quantity::Y,
        Quantity::Throttles,
    ];
    for (area, q) in areas.into_iter().zip(quantities) {
        draw_panel(&area, fig, q, t_end).map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}

/// One row above the panels: a line sample and name per model, the reference, and each
/// model's touch-down time.
fn draw_legend<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure<'_>,
    y: i32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let font: TextStyle = FontDesc::new(FontFamily::Name(FONT), 16.0, FontStyle::Normal).into();
    let mut entries: Vec<(String, RGBColor, u32, bool)> = fig
        .trajectories
        .iter()
        .map(|t| {
            (
                t.model.name().to_string(),
                color(t.model),
                width(t.model).max(2),
                t.model == ModelKind::Linear,
            )
        })
        .collect();
    if !fig.reference.is_empty() {
        entries.push(("reference".into(), REFERENCE, 2, true));
    }
    let mut x = 40;
    let mid = y + 10;
    for (name, c, width, dashed) in entries {
        let style = c.stroke_width(width);
        if dashed {
            root.draw(&PathElement::new(vec![(x, mid), (x + 12, mid)], style))?;
            root.draw(&PathElement::new(vec![(x + 18, mid), (x + 30, mid)], style))?;
        } else {
            root.draw(&PathElement::new(vec![(x, mid), (x + 30, mid)], style))?;
        }
        root.draw_text(&name, &font.color(&BLACK), (x + 38, y + 2))?;
        let (tw, _) = root.estimate_text_size(&name, &font)?;
        x += 38 + tw as i32 + 30;
    }
    let touchdowns: Vec<String> = fig
        .trajectories
        .iter()
        .filter_map(|t| {
            let td = t.contact?.touchdown_t_s.filter(|td| *td > 0.0)?;
            Some(format!("{} {td:.3} s", t.model))
        })
        .collect();
    if !touchdowns.is_empty() {
        let text = format!("touch-down (dashed marker): {}", touchdowns.join(", "));
        root.draw_text(&text, &font.color(&RGBColor(80, 80, 80)), (x + 10, y + 2))?;
    }
    Ok(())
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    fig: &Figure<'_>,
    q: Quantity,
    t_end: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let data = fig
        .trajectories
        .iter()
        .flat_map(|t| t.samples.iter().flat_map(move |s| q.values(s)));
    let refs = fig.reference.iter().filter_map(|r| q.reference(r));
    let (lo, hi) = y_range(data.chain(refs));
    let format = AxisFormat::new(lo, hi);
    let x_decimals = if t_end <= 5.0 { 1 } else { 0 };
    let mut chart = ChartBuilder::on(area)
        .caption(q.title(), (FONT, 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(90)
        .build_cartesian_2d(0.0..t_end, lo..hi)?;
    let desc = format.describe(q.label());
    chart
        .configure_mesh()
        .x_desc("t (s)")
        .y_desc(desc.as_str())
        .x_label_formatter(&|t| format!("{t:.x_decimals$}"))
        .y_label_formatter(&|v| format.tick(*v))
        .light_line_style(RGBColor(238, 238, 238))
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 16))
        .draw()?;
    if !fig.reference.is_empty() {
        // Drawn first, under the models; broken where the reference is undefined (landing).
        let mut run: Vec<(f64, f64)> = Vec::new();
        let mut runs = Vec::new();
        for r in fig.reference {
            match q.reference(r) {
                Some(v) => run.push((r.t_s, v)),
                None if !run.is_empty() => runs.push(std::mem::take(&mut run)),
                None => {}
            }
        }
        runs.push(run);
        for run in runs.into_iter().filter(|r| r.len() > 1) {
            chart.draw_series(DashedLineSeries::new(run, 8, 6, REFERENCE.stroke_width(2)))?;
        }
    }
    for t in fig.trajectories {
        let c = color(t.model);
        let style = c.stroke_width(width(t.model));
        let n = t.samples.first().map_or(0, |s| q.values(s).len());
        for k in 0..n {
            let points: Vec<(f64, f64)> =
                t.samples.iter().map(|s| (s.t_s, q.values(s)[k])).collect();
            if t.model == ModelKind::Linear {
                chart.draw_series(DashedLineSeries::new(points, 10, 6, style))?;
            } else {
                chart.draw_series(LineSeries::new(points, style))?;
            }
        }
    }
    if matches!(q, Quantity::Elevation) {
        for t in fig.trajectories {
            let Some(td) = t
                .contact
                .and_then(|c| c.touchdown_t_s)
                .filter(|td| *td > 0.0)
            else {
                continue;
            };
            chart.draw_series(DashedLineSeries::new(
                vec![(td, lo), (td, hi)],
                6,
                4,
                color(t.model).mix(0.8).stroke_width(2),
            ))?;
        }
    }
    Ok(())
}

crate::text::message_error!(
    /// Why a figure could not be drawn or rasterised (plotters' or resvg's message).
    FigureError
);

/// The figure as SVG text.
pub fn svg(fig: &Figure<'_>) -> Result<String, FigureError> {
    Ok(svg_of(FIGURE_SIZE, |root| draw(root, fig))?)
}

/// An SVG of `size` pixels drawn by `draw`, with the embedded font registered for measuring
/// and the SVG's font named as [`SVG_FONTS`].
pub(crate) fn svg_of(
    size: (u32, u32),
    draw: impl FnOnce(DrawingArea<SVGBackend<'_>, Shift>) -> Result<(), String>,
) -> Result<String, String> {
    register_font()?;
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
        draw(root)?;
    }
    Ok(out.replace(
        &format!("font-family=\"{FONT}\""),
        &format!("font-family=\"{SVG_FONTS}\""),
    ))
}

/// The fonts resvg renders with: the embedded DejaVu Sans only.
fn fonts() -> Arc<resvg::usvg::fontdb::Database> {
    static DB: OnceLock<Arc<resvg::usvg::fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = resvg::usvg::fontdb::Database::new();
        db.load_font_data(dejavu::sans::regular().to_vec());
        db.set_sans_serif_family("DejaVu Sans");
        Arc::new(db)
    })
    .clone()
}

/// The figure as PNG bytes: the SVG, rasterised anti-aliased.
pub fn png(fig: &Figure<'_>) -> Result<Vec<u8>, FigureError> {
    Ok(svg_to_png(&svg(fig)?, FIGURE_SIZE)?)
}

/// An SVG of `size` pixels rasterised anti-aliased with the embedded font.
pub(crate) fn svg_to_png(svg: &str, size: (u32, u32)) -> Result<Vec<u8>, String> {
    let options = resvg::usvg::Options {
        fontdb: fonts(),
        ..resvg::usvg::Options::default()
    };
    let tree = resvg::usvg::Tree::from_str(svg, &options).map_err(|e| e.to_string())?;
    let (w, h) = size;
    let mut pixmap =
        resvg::tiny_skia::Pixmap::new(w, h).ok_or("cannot allocate the PNG's pixels")?;
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::default(),
        &mut pixmap.as_mut(),
    );
    pixmap.encode_png().map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_take_an_offset_or_a_power_of_ten_where_ticks_would_be_long() {
        // Elevation 10.000003 ± 3e-6 m: ticks relative to 10, in micrometres.
        let f = AxisFormat::new(10.0 - 3e-6, 10.0 + 3e-6);
        assert_eq!((f.offset, f.exp), (10.0, -6));
        assert_eq!(f.tick(10.0 + 2e-6), "2");
        assert_eq!(f.describe("elevation (m)"), "elevation (m) − 10 (×1e-6)");
        // An ordinary axis: no offset, no power, one decimal for ticks ~0.2 apart.
        let f = AxisFormat::new(-0.5, 0.5);
        assert_eq!((f.offset, f.exp, f.decimals), (0.0, 0, 1));
        assert_eq!(f.tick(-1e-17), "0.0", "no -0.0 tick");
    }

    #[test]
    fn a_flat_panel_gets_a_unit_range() {
        let (lo, hi) = y_range([2.0, 2.0 + 1e-12].into_iter());
        assert!(
            (lo - 1.5).abs() < 1e-9 && (hi - 2.5).abs() < 1e-9,
            "{lo} {hi}"
        );
        assert_eq!(y_range([f64::NAN].into_iter()), (-1.0, 1.0));
        assert_eq!(y_range([1e308].into_iter()), (-1.0, 1.0));
    }
}
