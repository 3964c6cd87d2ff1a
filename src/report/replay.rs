//! The 3D replay: one self-contained HTML page per run, the three.js viewer of `replay/`
//! (bundled by esbuild, with three.js's licence) inlined beside the run's frames.
//!
//! Frames are the run's own samples, every k-th so that there are at most 60 per second of
//! simulated time (and always the last): their times, positions and attitudes are the CSV's
//! exactly (float64, base64), the throttles and wind float32. The page draws the airframe from
//! its collision shapes with the rotor discs at their hubs, each model as its own vehicle.

use crate::airframe::{Airframe, Shape};
use crate::models::ModelKind;
use crate::sim::{RunError, Sample, SampleSink};
use crate::world::{ContactEvent, Obstacle};
use base64::Engine;
use serde_json::{json, Value};

/// The viewer, built from `replay/src/replay.js` by `npm run build` in `replay/`.
const BUNDLE: &str = include_str!("../../replay/dist/replay.bundle.js");
/// three.js's licence, which the page carries with the bundle.
const THREE_LICENSE: &str = include_str!("../../replay/dist/three-LICENSE");

/// At most this many frames per second of simulated time.
pub const REPLAY_FPS: f64 = 60.0;

/// Each model's colour (CSS), as in the figures.
pub fn replay_colour(model: ModelKind) -> &'static str {
    match model {
        ModelKind::Rapier => "#e66101",
        ModelKind::Full => "#202020",
        ModelKind::Nonlinear => "#1f78b4",
        ModelKind::Linear => "#d7191c",
    }
}

/// One model's frames as they come.
#[derive(Debug, Default)]
struct Track {
    count: u64,
    times: Vec<f64>,
    pose: Vec<f64>,
    throttles: Vec<f32>,
    contact: Vec<u8>,
    wind: Vec<f32>,
    has_contact: bool,
    pending: Option<Sample>,
    touchdown: Option<(f64, [f64; 3])>,
    was_in_contact: Option<bool>,
}

impl Track {
    fn push(&mut self, s: &Sample) {
        let q = s.state.attitude.q_earth_body();
        let p = s.state.position_earth_m;
        self.times.push(s.t_s);
        self.pose.extend([p.x, p.y, p.z, q.w, q.i, q.j, q.k]);
        self.throttles.extend(s.throttles.map(|d| d as f32));
        self.contact
            .push(u8::from(s.contact.is_some_and(|c| c.in_contact)));
        self.wind.extend(s.wind_earth_mps.iter().map(|w| *w as f32));
    }
}

/// A [`SampleSink`] that keeps the frames of the replay: every `stride`-th sample of each
/// model, and its last.
#[derive(Debug)]
pub struct ReplayFrames {
    stride: u64,
    /// Per vehicle: its name, colour and frames.
    tracks: Vec<(String, String, Track)>,
    /// A world's tracks: each one's model and vehicle index, model by model (empty
    /// otherwise).
    world: Vec<(ModelKind, usize)>,
}

/// Ten distinct colours (matplotlib's tab10), cycled over a world's vehicles.
const VEHICLE_COLOURS: [&str; 10] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf",
];

/// What a world's page shows besides its frames.
#[derive(Debug, Clone, Copy)]
pub struct WorldReplay<'a> {
    /// The vehicles' names, in the world's order.
    pub vehicles: &'a [String],
    /// Each vehicle's airframe, in the world's order.
    pub airframes: &'a [&'a Airframe],
    /// The obstacles.
    pub obstacles: &'a [Obstacle],
    /// Every contact start, with its model.
    pub contacts: &'a [(ModelKind, &'a ContactEvent)],
}

impl ReplayFrames {
    /// Frames for `models` sampled every `sample_s`: a stride of `ceil(1 / (60 sample_s))`.
    pub fn new(models: &[ModelKind], sample_s: f64) -> Self {
        let per_frame = (1.0 / (REPLAY_FPS * sample_s)).ceil();
        let stride = if per_frame.is_finite() && per_frame >= 1.0 {
            per_frame.min(1e9) as u64
        } else {
            1
        };
        Self {
            stride,
            world: Vec::new(),
            tracks: models
                .iter()
                .map(|m| {
                    (
                        m.name().to_string(),
                        replay_colour(*m).to_string(),
                        Track::default(),
                    )
                })
                .collect(),
        }
    }

    /// Frames for vehicles of the caller's naming and colour (CSS), e.g. a sweep's runs.
    pub fn for_vehicles(vehicles: &[(String, String)], sample_s: f64) -> Self {
        let mut r = Self::new(&[], sample_s);
        r.tracks = vehicles
            .iter()
            .map(|(n, c)| (n.clone(), c.clone(), Track::default()))
            .collect();
        r
    }

    /// Frames for a world's `vehicles` on each of `models`: a track per model and vehicle,
    /// model by model, coloured by vehicle (the first model's drawn solid, the others
    /// translucent). Samples go in with [`ReplayFrames::push_world`].
    pub fn for_world(models: &[ModelKind], vehicles: &[String], sample_s: f64) -> Self {
        let mut r = Self::new(&[], sample_s);
        for m in models {
            for (i, v) in vehicles.iter().enumerate() {
                let colour = VEHICLE_COLOURS[i % VEHICLE_COLOURS.len()];
                r.tracks
                    .push((format!("{m} {v}"), colour.to_string(), Track::default()));
                r.world.push((*m, i));
            }
        }
        r
    }

    /// Adds vehicle `vehicle`'s sample on `model` (a [`ReplayFrames::for_world`] replay).
    pub fn push_world(&mut self, model: ModelKind, vehicle: usize, s: &Sample) {
        if let Some(k) = self.world.iter().position(|w| *w == (model, vehicle)) {
            self.push(k, s);
        }
    }

    /// Adds a sample of vehicle `index` (in [`ReplayFrames::for_vehicles`]' order).
    pub fn push(&mut self, index: usize, s: &Sample) {
        let stride = self.stride;
        if let Some((_, _, t)) = self.tracks.get_mut(index) {
            t.take(s, stride);
        }
    }

    /// Samples between frames.
    pub fn stride(&self) -> u64 {
        self.stride
    }
}

impl SampleSink for ReplayFrames {
    fn sample(&mut self, model: ModelKind, s: &Sample) -> Result<(), RunError> {
        let stride = self.stride;
        if let Some((_, _, t)) = self.tracks.iter_mut().find(|(m, _, _)| m == model.name()) {
            t.take(s, stride);
        }
        Ok(())
    }
}

impl Track {
    /// Keeps `s` if it is a frame (every `stride`-th sample), and the contact markers.
    fn take(&mut self, s: &Sample, stride: u64) {
        let t = self;
        if let Some(c) = s.contact {
            t.has_contact = true;
            // A landing: contact after a sample without (touch-down markers).
            if c.in_contact && t.was_in_contact == Some(false) && t.touchdown.is_none() {
                let p = s.state.position_earth_m;
                t.touchdown = Some((s.t_s, [p.x, p.y, p.z]));
            }
            t.was_in_contact = Some(c.in_contact);
        }
        if t.count.is_multiple_of(stride) {
            t.push(s);
            t.pending = None;
        } else {
            t.pending = Some(*s);
        }
        t.count += 1;
    }
}

/// The colour of a flight log's measured track (green, apart from every model's).
pub const MEASURED_COLOUR: &str = "#1a9850";

/// A flight log's replay page (`flightlog predict --replay`): its measured track and each
/// model's prediction restarted at every start point ([`crate::flightlog::predict_tracks`]),
/// each frame of every track kept.
pub fn predict_replay_html(
    name: &str,
    description: &str,
    airframe: &Airframe,
    tracks: &[crate::flightlog::Track],
) -> String {
    let vehicles: Vec<(String, String)> = tracks
        .iter()
        .map(|(n, _)| {
            let colour = match n.parse::<ModelKind>() {
                Ok(m) => replay_colour(m),
                Err(_) => MEASURED_COLOUR,
            };
            (n.clone(), colour.to_string())
        })
        .collect();
    // Stride 1: the tracks come at their frame rate already.
    let mut frames = ReplayFrames::for_vehicles(&vehicles, 1.0 / REPLAY_FPS);
    for (i, (_, states)) in tracks.iter().enumerate() {
        for (t_s, state, throttles) in states {
            frames.push(
                i,
                &Sample {
                    t_s: *t_s,
                    state: *state,
                    throttles: *throttles,
                    contact: None,
                    wind_earth_mps: nalgebra::Vector3::zeros(),
                    measured: None,
                    rotor_speeds_radps: None,
                },
            );
        }
    }
    frames.into_html(&ReplayInfo {
        name,
        description,
        airframe,
        ground: false,
        wind: false,
        world: None,
        courses: &[],
    })
}

/// What the page shows besides the frames.
#[derive(Debug, Clone, Copy)]
pub struct ReplayInfo<'a> {
    /// Scenario name.
    pub name: &'a str,
    /// Its one-line description.
    pub description: &'a str,
    /// The airframe drawn.
    pub airframe: &'a Airframe,
    /// A ground plane at z = 0.
    pub ground: bool,
    /// The run has wind.
    pub wind: bool,
    /// A world's vehicles, obstacles and contacts (`None`: one vehicle per track, drawn
    /// with `airframe`).
    pub world: Option<WorldReplay<'a>>,
    /// The references to draw, dashed: each vehicle's course (its index in a world, 0 for
    /// one vehicle) as positions, earth frame, m.
    pub courses: &'a [(usize, Vec<nalgebra::Vector3<f64>>)],
}

fn b64<T: Copy, const N: usize>(values: &[T], to_bytes: impl Fn(T) -> [u8; N]) -> String {
    let mut bytes = Vec::new();
    for v in values {
        bytes.extend(to_bytes(*v));
    }
    base64::engine::general_purpose::STANDARD.encode(bytes)
}

/// `text` safe inside HTML element content.
fn html_escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A shape as the page draws it: its kind and dimensions, m.
fn shape_json(shape: &Shape) -> Value {
    match shape {
        Shape::Box { size_m } => json!({"kind": "box", "size": [size_m.x, size_m.y, size_m.z]}),
        Shape::Sphere { radius_m } => json!({"kind": "sphere", "radius": radius_m}),
        Shape::Cylinder { radius_m, length_m } => {
            json!({"kind": "cylinder", "radius": radius_m, "length": length_m})
        }
        Shape::Capsule { radius_m, length_m } => {
            json!({"kind": "capsule", "radius": radius_m, "length": length_m})
        }
    }
}

/// An obstacle as the page draws it: its shape, name and pose in the earth frame.
fn obstacle_json(o: &Obstacle) -> Value {
    let c = o.primitive();
    let p = c.pose_base.translation.vector;
    let q = c.pose_base.rotation;
    let mut v = shape_json(&c.shape);
    v["name"] = json!(o.name);
    v["position"] = json!([p.x, p.y, p.z]);
    v["quaternion"] = json!([q.w, q.i, q.j, q.k]);
    v
}

/// The airframe as the page draws it: shapes and rotors relative to the centre of mass, body
/// axes.
fn airframe_json(af: &Airframe) -> Value {
    let shapes: Vec<Value> = af
        .collision
        .iter()
        .map(|c| {
            let p = c.pose_base.translation.vector - af.com_base_m;
            let q = c.pose_base.rotation;
            let mut v = shape_json(&c.shape);
            v["position"] = json!([p.x, p.y, p.z]);
            v["quaternion"] = json!([q.w, q.i, q.j, q.k]);
            v
        })
        .collect();
    let rotors: Vec<Value> = af
        .rotors
        .iter()
        .map(|r| {
            let p = r.position_body_m;
            json!({
                "position": [p.x, p.y, p.z],
                "radius": r.radius_m.unwrap_or(0.0),
                "spin": if r.yaw_sign > 0.0 { "cw" } else { "ccw" },
            })
        })
        .collect();
    json!({
        "name": af.name,
        "shapes": shapes,
        "rotors": rotors,
        "no_collision": af.collision.is_empty(),
    })
}

impl ReplayFrames {
    /// The page: the frames of every model, the airframe, and the viewer.
    pub fn into_html(self, info: &ReplayInfo<'_>) -> String {
        // A world's airframes, each once, and each vehicle's among them.
        let mut airframes: Vec<&Airframe> = Vec::new();
        let mut airframe_of: Vec<usize> = Vec::new();
        for a in info.world.iter().flat_map(|w| w.airframes.iter()) {
            let k = airframes.iter().position(|b| *b == *a).unwrap_or_else(|| {
                airframes.push(a);
                airframes.len() - 1
            });
            airframe_of.push(k);
        }
        let mut models = Vec::new();
        for (k, (name, colour, mut t)) in self.tracks.into_iter().enumerate() {
            if let Some(last) = t.pending.take() {
                t.push(&last);
            }
            if t.times.is_empty() {
                continue;
            }
            let mut track = json!({
                "name": name,
                "color": colour,
                "times_b64": b64(&t.times, f64::to_le_bytes),
                "pose_b64": b64(&t.pose, f64::to_le_bytes),
                "throttles_b64": b64(&t.throttles, f32::to_le_bytes),
                "contact_b64": t.has_contact.then(|| b64(&t.contact, |v: u8| [v])),
                "wind_b64": info.wind.then(|| b64(&t.wind, f32::to_le_bytes)),
                "touchdown": t.touchdown.map(|(t_s, p)| json!({"t_s": t_s, "position": p})),
            });
            if let (Some(w), Some((model, vehicle))) = (&info.world, self.world.get(k)) {
                track["model"] = json!(model.name());
                track["vehicle"] = json!(w.vehicles.get(*vehicle));
                track["airframe"] = json!(airframe_of.get(*vehicle).copied().unwrap_or(0));
                track["primary"] = json!(Some(model) == self.world.first().map(|(m, _)| m));
            }
            models.push(track);
        }
        let mut data = json!({
            "format": 1,
            "scenario": info.name,
            "description": info.description,
            "ground": info.ground,
            "airframe": airframe_json(info.airframe),
            "models": models,
        });
        if !info.courses.is_empty() {
            data["references"] = info
                .courses
                .iter()
                .map(|(vehicle, points)| {
                    let flat: Vec<f64> = points.iter().flat_map(|p| [p.x, p.y, p.z]).collect();
                    json!({
                        "vehicle": info.world.as_ref().and_then(|w| w.vehicles.get(*vehicle)),
                        "points_b64": b64(&flat, f64::to_le_bytes),
                    })
                })
                .collect();
        }
        if let Some(w) = &info.world {
            data["format"] = json!(2);
            data["airframes"] = airframes.iter().map(|a| airframe_json(a)).collect();
            data["obstacles"] = w.obstacles.iter().map(obstacle_json).collect();
            data["contacts"] = w
                .contacts
                .iter()
                .map(|(m, c)| {
                    let p = c.position_earth_m;
                    json!({
                        "model": m.name(),
                        "t_s": c.t_s,
                        "vehicle": c.vehicle,
                        "other": c.other,
                        "position": [p.x, p.y, p.z],
                    })
                })
                .collect();
        }
        // Inside <script>: no "</script>" can appear once every '<' is escaped (JSON strings
        // allow \u003c; nothing else in the JSON has a '<').
        let data = data.to_string().replace('<', "\\u003c");
        let title = if info.description.is_empty() {
            info.name.to_string()
        } else {
            format!("{}: {}", info.name, info.description)
        };
        let licence = THREE_LICENSE.replace("*/", "* /");
        let bundle = BUNDLE.replace("</script", "<\\/script");
        format!(
            r#"<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{name} · quadsim replay</title>
<style>{CSS}</style>
</head>
<body>
<div id="view"></div>
<pre id="hud"></pre>
<div id="legend"><div class="title">{title}</div></div>
<div id="bar">
<button id="play" title="play or pause (space)">play</button>
<input id="slider" type="range" min="0" max="1000" value="0" title="time">
<span id="clock"></span>
<label title="playback speed (+ and -)">speed <select id="speed"><option value="0.1">0.1x</option><option value="0.25">0.25x</option><option value="0.5">0.5x</option><option value="1" selected>1x</option><option value="2">2x</option><option value="5">5x</option><option value="10">10x</option></select></label>
<label title="the camera follows the selected model (f)"><input id="follow" type="checkbox" checked> follow</label>
<span class="keys">space play/pause · ←/→ frame · +/− speed · f follow · 1-4 model · r restart · drag to orbit, wheel to zoom</span>
</div>
<script id="quadsim-data" type="application/json">{data}</script>
<script>
/* The viewer of quadsim (replay/src/replay.js), bundled with three.js 0.187.0 from npm.
three.js licence:
{licence}*/
{bundle}</script>
</body>
</html>
"#,
            name = html_escape(info.name),
            title = html_escape(&title),
        )
    }
}

const CSS: &str = "html,body{margin:0;height:100%;overflow:hidden;font:13px/1.35 system-ui,sans-serif;background:#dfe7ee}\
#view{position:absolute;inset:0 0 44px 0}\
#hud{position:absolute;left:10px;top:8px;margin:0;padding:6px 9px;background:rgba(255,255,255,.82);border-radius:4px;font:12px/1.4 ui-monospace,monospace;white-space:pre}\
#legend{position:absolute;right:10px;top:8px;max-width:40%;padding:6px 9px;background:rgba(255,255,255,.82);border-radius:4px}\
#legend .title{font-weight:600;margin-bottom:4px}\
#legend .model{display:inline-flex;align-items:center;gap:5px;margin:2px 6px 2px 0;border:1px solid #bbb;background:#fff;border-radius:3px;padding:1px 6px;cursor:pointer}\
#legend .model.on{border-color:#333;font-weight:600}\
#legend .swatch{width:14px;height:4px;display:inline-block}\
#legend .note{color:#a00;margin-top:4px}\
#legend .contacts{color:#c00;margin-top:4px}\
#bar{position:absolute;left:0;right:0;bottom:0;height:44px;display:flex;align-items:center;gap:10px;padding:0 10px;background:#f7f9fb;border-top:1px solid #ccd}\
#slider{flex:1}\
#bar .keys{color:#667;font-size:11px}";

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::State;

    fn sample(t_s: f64) -> Sample {
        Sample {
            t_s,
            state: State::at_rest(nalgebra::Vector3::new(t_s, 0.0, 10.0)),
            ..Default::default()
        }
    }

    #[test]
    fn frames_are_every_kth_sample_and_the_last_at_most_60_per_second() {
        // Samples every 10 ms: 100 per second, so every 2nd (50 per second); 1 ms: every 17th.
        assert_eq!(ReplayFrames::new(&[ModelKind::Full], 0.01).stride(), 2);
        assert_eq!(ReplayFrames::new(&[ModelKind::Full], 0.001).stride(), 17);
        assert_eq!(ReplayFrames::new(&[ModelKind::Full], 0.1).stride(), 1);
        let mut r = ReplayFrames::new(&[ModelKind::Full], 0.01);
        for k in 0..=7 {
            assert!(r.sample(ModelKind::Full, &sample(k as f64 * 0.01)).is_ok());
        }
        let (_, _, t) = &mut r.tracks[0];
        if let Some(last) = t.pending.take() {
            t.push(&last);
        }
        assert_eq!(t.times, vec![0.0, 0.02, 0.04, 0.06, 0.07]);
        // The pose is the state's: x equals the time here, exactly.
        assert_eq!(t.pose[7 * 4], 0.07);
    }

    #[test]
    fn no_text_of_the_run_can_close_the_script_or_inject_markup(
    ) -> Result<(), Box<dyn std::error::Error>> {
        let af = Airframe::from_urdf(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/quadrotor.urdf"),
        )?;
        let mut r = ReplayFrames::new(&[ModelKind::Full], 0.01);
        assert!(r.sample(ModelKind::Full, &sample(0.0)).is_ok());
        let html = r.into_html(&ReplayInfo {
            name: "x",
            description: "</script><script>alert(1)</script> & <b>",
            airframe: &af,
            ground: false,
            wind: false,
            world: None,
            courses: &[],
        });
        // Exactly the page's own two scripts open and close; the description is escaped.
        assert_eq!(html.matches("<script").count(), 2);
        assert_eq!(html.matches("</script>").count(), 2);
        assert!(html.contains("&lt;/script&gt;&lt;script&gt;alert(1)"));
        Ok(())
    }

    #[test]
    fn a_world_page_names_its_tracks_and_carries_each_airframe_once(
    ) -> Result<(), Box<dyn std::error::Error>> {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
        let a = Airframe::from_urdf(dir.join("quadrotor.urdf"))?;
        let b = Airframe::from_urdf(dir.join("crazyflie.urdf"))?;
        let names: Vec<String> = ["p", "q", "r"].map(String::from).to_vec();
        let mut r = ReplayFrames::for_world(&[ModelKind::Rapier, ModelKind::Full], &names, 0.01);
        for m in [ModelKind::Rapier, ModelKind::Full] {
            for v in 0..3 {
                r.push_world(m, v, &sample(0.0));
            }
        }
        let html = r.into_html(&ReplayInfo {
            name: "w",
            description: "",
            airframe: &a,
            ground: false,
            wind: false,
            world: Some(WorldReplay {
                vehicles: &names,
                airframes: &[&a, &a, &b],
                obstacles: &[],
                contacts: &[],
            }),
            courses: &[],
        });
        let start = html.find("application/json\">").ok_or("no data")? + 18;
        let end = start + html[start..].find("</script>").ok_or("no end")?;
        let data: Value = serde_json::from_str(&html[start..end])?;
        // Two distinct airframes for three vehicles; the tracks model by model, by vehicle.
        assert_eq!(data["airframes"].as_array().map(Vec::len), Some(2));
        let tracks = data["models"].as_array().ok_or("no tracks")?;
        let of = |k: &str| tracks.iter().map(|t| t[k].clone()).collect::<Vec<_>>();
        assert_eq!(
            of("name"),
            ["rapier p", "rapier q", "rapier r", "full p", "full q", "full r"].map(|s| json!(s))
        );
        assert_eq!(of("airframe"), [0, 0, 1, 0, 0, 1].map(|k| json!(k)));
        assert_eq!(
            of("primary"),
            [true, true, true, false, false, false].map(|k| json!(k))
        );
        Ok(())
    }
}
