// quadsim's 3D replay: reads the run embedded in the page (a JSON <script id="quadsim-data">)
// and draws every model's vehicle, in the earth frame (z up, metres), with three.js.
// `window.quadsimReplay` gives tests and embedding pages ready, duration, seek(t) and
// pose(model) (pose(model, vehicle) in a world of several vehicles, whose page also draws the
// obstacles and a marker at every contact from its start).

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

THREE.Object3D.DEFAULT_UP.set(0, 0, 1);

/** Little-endian float64 / float32 / uint8 arrays from base64. */
function bytes(b64) {
  const bin = atob(b64);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}
const f64 = (b64) => new Float64Array(bytes(b64).buffer);
const f32 = (b64) => new Float32Array(bytes(b64).buffer);

const data = JSON.parse(document.getElementById('quadsim-data').textContent);
// Each model has its own frames (a model may stop early); the replay spans all of them.
const models = data.models.map((m) => {
  const times = f64(m.times_b64);
  return {
    ...m,
    times, // s, the samples' exact times
    n: times.length,
    pose: f64(m.pose_b64), // x y z qw qx qy qz per frame
    throttles: f32(m.throttles_b64), // 4 per frame
    contact: m.contact_b64 ? bytes(m.contact_b64) : null, // 0/1 per frame
    wind: m.wind_b64 ? f32(m.wind_b64) : null, // 3 per frame, earth frame, m/s
  };
});
const t0 = Math.min(...models.map((m) => m.times[0]));
const tEnd = Math.max(...models.map((m) => m.times[m.n - 1]));
const duration = tEnd - t0;
const hasWind = models.some((m) => m.wind);
// A world of several vehicles (format 2): each track is a model's vehicle, with its airframe.
const world = data.format >= 2;
const airframeOf = (m) => (data.airframes && data.airframes[m.airframe]) || data.airframe;
const allAirframes = data.airframes || [data.airframe];

// --- scene ---------------------------------------------------------------------------------
const canvasHost = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
canvasHost.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xdfe7ee);
scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(3, -4, 8);
scene.add(sun);

// The vehicle's size sets the camera distance and marker sizes.
const armM = Math.max(0.05, ...allAirframes.flatMap((a) => a.rotors.map((r) => Math.hypot(r.position[0], r.position[1]))));
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 5000);
const controls = new OrbitControls(camera, renderer.domElement);
controls.enableDamping = false;

if (data.ground) {
  const size = 40;
  const grid = new THREE.GridHelper(size, size, 0x55606a, 0x9aa6b0);
  grid.rotation.x = Math.PI / 2; // GridHelper lies in x-z; turn it into the ground plane z = 0
  scene.add(grid);
  const plane = new THREE.Mesh(
    new THREE.PlaneGeometry(size, size),
    new THREE.MeshStandardMaterial({ color: 0xc9d1c4, roughness: 1 }),
  );
  plane.position.z = -0.002;
  scene.add(plane);
}
scene.add(new THREE.AxesHelper(armM * 1.5)); // earth axes at the origin: x red, y green, z blue

/** A mesh of a shape (box, sphere, cylinder or capsule along z) at its pose; null if unknown. */
function shapeMesh(s, mat) {
  let geom;
  if (s.kind === 'box') geom = new THREE.BoxGeometry(s.size[0], s.size[1], s.size[2]);
  else if (s.kind === 'sphere') geom = new THREE.SphereGeometry(s.radius, 20, 14);
  else if (s.kind === 'cylinder') geom = new THREE.CylinderGeometry(s.radius, s.radius, s.length, 20).rotateX(Math.PI / 2);
  else if (s.kind === 'capsule') geom = new THREE.CapsuleGeometry(s.radius, s.length, 6, 16).rotateX(Math.PI / 2);
  else return null;
  const mesh = new THREE.Mesh(geom, mat);
  mesh.position.fromArray(s.position);
  mesh.quaternion.set(s.quaternion[1], s.quaternion[2], s.quaternion[3], s.quaternion[0]);
  return mesh;
}

/** One vehicle: the collision shapes, the rotor discs with a spinning blade, a trail. */
function makeVehicle(m, primary) {
  const af = airframeOf(m);
  const group = new THREE.Group();
  const mat = new THREE.MeshStandardMaterial({
    color: m.color, roughness: 0.6, metalness: 0.1,
    transparent: !primary, opacity: primary ? 1 : 0.55,
  });
  for (const s of af.shapes) {
    const mesh = shapeMesh(s, mat);
    if (mesh) group.add(mesh);
  }
  const blades = [];
  for (const r of af.rotors) {
    const radius = r.radius > 0 ? r.radius : armM * 0.45;
    const disc = new THREE.Mesh(
      new THREE.CircleGeometry(radius, 32),
      new THREE.MeshBasicMaterial({ color: m.color, transparent: true, opacity: 0.22, side: THREE.DoubleSide, depthWrite: false }),
    );
    disc.position.fromArray(r.position);
    group.add(disc);
    const hub = new THREE.Group();
    hub.position.fromArray(r.position);
    const blade = new THREE.Mesh(
      new THREE.BoxGeometry(radius * 2, radius * 0.12, radius * 0.03),
      new THREE.MeshStandardMaterial({ color: 0x222222 }),
    );
    hub.add(blade);
    // The spin-direction marker: a tip on one blade end, leading in the direction of rotation.
    const tip = new THREE.Mesh(
      new THREE.ConeGeometry(radius * 0.12, radius * 0.3, 10).rotateZ(r.spin === 'cw' ? Math.PI : 0),
      new THREE.MeshBasicMaterial({ color: 0xffffff }),
    );
    tip.position.set(radius * 0.85, 0, radius * 0.04);
    hub.add(tip);
    group.add(hub);
    // Seen from above, cw is a negative turn about +z.
    blades.push({ hub, sign: r.spin === 'cw' ? -1 : 1, angle: 0 });
  }
  scene.add(group);
  const trailGeom = new THREE.BufferGeometry();
  const trailPos = new Float32Array(m.n * 3);
  for (let i = 0; i < m.n; i++) {
    trailPos[3 * i] = m.pose[7 * i];
    trailPos[3 * i + 1] = m.pose[7 * i + 1];
    trailPos[3 * i + 2] = m.pose[7 * i + 2];
  }
  trailGeom.setAttribute('position', new THREE.BufferAttribute(trailPos, 3));
  trailGeom.setDrawRange(0, 1);
  const trail = new THREE.Line(trailGeom, new THREE.LineBasicMaterial({ color: m.color }));
  scene.add(trail);
  let touchdown = null;
  if (m.touchdown) {
    touchdown = new THREE.Mesh(
      new THREE.RingGeometry(armM * 0.9, armM * 1.1, 32),
      new THREE.MeshBasicMaterial({ color: m.color, side: THREE.DoubleSide }),
    );
    touchdown.position.set(m.touchdown.position[0], m.touchdown.position[1], 0.003);
    touchdown.visible = false;
    scene.add(touchdown);
  }
  const contactDot = new THREE.Mesh(
    new THREE.SphereGeometry(armM * 0.08, 12, 8),
    new THREE.MeshBasicMaterial({ color: 0xd00000 }),
  );
  contactDot.visible = false;
  scene.add(contactDot);
  return { group, blades, trail, touchdown, contactDot };
}
const vehicles = models.map((m, i) => ({ m, frame: 0, ...makeVehicle(m, world ? m.primary : i === 0) }));

// A world's obstacles (grey, translucent) and a red marker at every contact from its start.
const obstacleMat = new THREE.MeshStandardMaterial({ color: 0x8a939c, roughness: 0.9, transparent: true, opacity: 0.6 });
const obstacles = (data.obstacles || []).map((o) => shapeMesh(o, obstacleMat)).filter((x) => x);
obstacles.forEach((o) => scene.add(o));
const contacts = (data.contacts || []).map((c) => {
  const dot = new THREE.Mesh(
    new THREE.SphereGeometry(armM * 0.15, 14, 10),
    new THREE.MeshBasicMaterial({ color: 0xe00000 }),
  );
  dot.position.fromArray(c.position);
  dot.visible = false;
  scene.add(dot);
  return { c, dot };
});
// Each reference (a trajectory's or a path's course), dashed: dark green, or in a world its
// vehicle's first track's colour.
const references = (data.references || []).map((r) => {
  const pts = f64(r.points_b64);
  const geom = new THREE.BufferGeometry();
  geom.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(pts), 3));
  const owner = r.vehicle == null ? null : models.find((m) => m.vehicle === r.vehicle);
  const line = new THREE.Line(geom, new THREE.LineDashedMaterial({
    color: owner ? owner.color : 0x1b7837,
    dashSize: armM * 0.8,
    gapSize: armM * 0.5,
  }));
  line.computeLineDistances();
  scene.add(line);
  return { vehicle: r.vehicle, points: pts };
});
let windArrow = null;
if (hasWind) {
  windArrow = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 1, 0x2060c0, armM * 0.6, armM * 0.3);
  scene.add(windArrow);
}

// --- time ----------------------------------------------------------------------------------
/** Index i with times[i] <= t < times[i+1] (clamped). */
function frameAt(times, t) {
  const n = times.length;
  if (t <= times[0]) return 0;
  if (t >= times[n - 1]) return n - 1;
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

const qa = new THREE.Quaternion();
const qb = new THREE.Quaternion();
let now = t0;
let lastSpinT = t0;
let selected = 0;

/** Puts every vehicle where it is at `t`: exactly the stored frame at a frame's time; between
 * frames, position linearly and attitude by slerp. */
function place(t) {
  now = Math.min(Math.max(t, t0), tEnd);
  const spinDt = now - lastSpinT;
  lastSpinT = now;
  for (const v of vehicles) {
    const times = v.m.times;
    const tv = Math.min(now, times[v.m.n - 1]);
    const i = frameAt(times, tv);
    const j = Math.min(i + 1, v.m.n - 1);
    const a = j > i ? (tv - times[i]) / (times[j] - times[i]) : 0;
    v.frame = i;
    const p = v.m.pose;
    const I = 7 * i;
    const J = 7 * j;
    if (a === 0) {
      v.group.position.set(p[I], p[I + 1], p[I + 2]);
      v.group.quaternion.set(p[I + 4], p[I + 5], p[I + 6], p[I + 3]);
    } else {
      v.group.position.set(
        p[I] + (p[J] - p[I]) * a,
        p[I + 1] + (p[J + 1] - p[I + 1]) * a,
        p[I + 2] + (p[J + 2] - p[I + 2]) * a,
      );
      qa.set(p[I + 4], p[I + 5], p[I + 6], p[I + 3]);
      qb.set(p[J + 4], p[J + 5], p[J + 6], p[J + 3]);
      v.group.quaternion.slerpQuaternions(qa, qb, a);
    }
    // Blades turn at a rate that follows the throttle (a visual 1 + 6δ turns per second of wall clock).
    for (let k = 0; k < v.blades.length; k++) {
      const b = v.blades[k];
      const d = v.m.throttles[4 * i + k] || 0;
      b.angle += b.sign * 2 * Math.PI * (d > 0 ? 1 + 6 * d : 0) * Math.abs(spinDt) / playSpeed;
      b.hub.rotation.z = b.angle;
    }
    v.trail.geometry.setDrawRange(0, i + 1);
    if (v.touchdown) v.touchdown.visible = now >= v.m.touchdown.t_s;
    const inContact = v.m.contact ? v.m.contact[i] === 1 : false;
    v.contactDot.visible = inContact;
    if (inContact) v.contactDot.position.set(v.group.position.x, v.group.position.y, 0.005);
  }
  for (const k of contacts) k.dot.visible = now >= k.c.t_s;
  const sel = vehicles[selected];
  const i = sel.frame;
  const wind = sel.m.wind || (vehicles.find((v) => v.m.wind) || sel).m.wind;
  if (windArrow && wind) {
    const k = Math.min(i, wind.length / 3 - 1);
    const w = new THREE.Vector3(wind[3 * k], wind[3 * k + 1], wind[3 * k + 2]);
    const speed = w.length();
    windArrow.visible = speed > 1e-9;
    if (speed > 1e-9) {
      windArrow.setDirection(w.clone().normalize());
      windArrow.setLength(armM * (1.5 + speed), armM * 0.6, armM * 0.3);
      const g = vehicles[selected].group.position;
      windArrow.position.set(g.x - w.x / speed * armM * 4, g.y - w.y / speed * armM * 4, g.z);
    }
  }
  if (follow) {
    const g = vehicles[selected].group.position;
    const shift = new THREE.Vector3().subVectors(g, controls.target);
    controls.target.add(shift);
    camera.position.add(shift);
  }
  hud(i);
}

// --- heads-up display, legend and controls ------------------------------------------------
const deg = (r) => (r * 180) / Math.PI;
const fmt = (x, n = 3) => (Math.abs(x) < 5e-13 ? 0 : x).toFixed(n);
function hud(i) {
  const v = vehicles[selected];
  const q = v.group.quaternion;
  const e = new THREE.Euler().setFromQuaternion(q, 'ZYX');
  const p = v.group.position;
  const d = Array.from(v.m.throttles.slice(4 * i, 4 * i + 4)).map((x) => x.toFixed(3));
  document.getElementById('hud').textContent =
    `${v.m.name}   t = ${fmt(now, 3)} s\n` +
    `position  x ${fmt(p.x)}  y ${fmt(p.y)}  z ${fmt(p.z)} m\n` +
    `attitude  roll ${fmt(deg(e.x), 2)}  pitch ${fmt(deg(e.y), 2)}  yaw ${fmt(deg(e.z), 2)} deg\n` +
    `throttles ${d.join('  ')}` +
    (v.m.wind ? `\nwind      ${fmt(v.m.wind[3 * i], 2)} ${fmt(v.m.wind[3 * i + 1], 2)} ${fmt(v.m.wind[3 * i + 2], 2)} m/s` : '');
  slider.value = String(duration > 0 ? ((now - t0) / duration) * 1000 : 0);
  document.getElementById('clock').textContent = `${fmt(now, 2)} / ${fmt(tEnd, 2)} s`;
}

const legend = document.getElementById('legend');
models.forEach((m, i) => {
  const item = document.createElement('button');
  item.className = 'model';
  const swatch = document.createElement('span');
  swatch.className = 'swatch';
  swatch.style.background = m.color;
  item.append(swatch, document.createTextNode(m.name));
  item.title = `follow ${m.name} (key ${i + 1})`;
  item.onclick = () => select(i);
  legend.appendChild(item);
});
if (contacts.length) {
  const note = document.createElement('div');
  note.className = 'contacts';
  note.textContent = `${contacts.length} contact${contacts.length === 1 ? '' : 's'} (red markers, from their start)`;
  legend.appendChild(note);
}
if (references.length) {
  const note = document.createElement('div');
  note.className = 'note';
  note.textContent = `dashed: the reference${references.length === 1 ? '' : 's'}`;
  legend.appendChild(note);
}
if (allAirframes.some((a) => a.no_collision)) {
  const note = document.createElement('div');
  note.className = 'note';
  note.textContent = 'airframe has no collision shape: rotors only';
  legend.appendChild(note);
}
function select(i) {
  selected = Math.max(0, Math.min(models.length - 1, i));
  legend.querySelectorAll('.model').forEach((el, k) => el.classList.toggle('on', k === selected));
  place(now);
  render();
}

const slider = document.getElementById('slider');
const playBtn = document.getElementById('play');
const speedSel = document.getElementById('speed');
const followBox = document.getElementById('follow');
let playing = false;
let playSpeed = 1;
let follow = !world; // a world is framed whole; one vehicle is followed
let wallLast = null;
playBtn.onclick = () => setPlaying(!playing);
speedSel.onchange = () => { playSpeed = Number(speedSel.value); };
followBox.onchange = () => { follow = followBox.checked; };
slider.oninput = () => { setPlaying(false); place(t0 + (Number(slider.value) / 1000) * duration); render(); };
function setPlaying(on) {
  playing = on;
  playBtn.textContent = on ? 'pause' : 'play';
  wallLast = null;
  if (on && now >= tEnd) place(t0);
}
const speeds = [0.1, 0.25, 0.5, 1, 2, 5, 10];
function stepSpeed(k) {
  const at = Math.max(0, speeds.indexOf(playSpeed));
  playSpeed = speeds[Math.max(0, Math.min(speeds.length - 1, at + k))];
  speedSel.value = String(playSpeed);
}
window.addEventListener('keydown', (ev) => {
  if (ev.key === ' ') { setPlaying(!playing); ev.preventDefault(); }
  else if (ev.key === 'ArrowRight' || ev.key === 'ArrowLeft') {
    setPlaying(false);
    const ts = vehicles[selected].m.times;
    const i = frameAt(ts, now);
    const next = ev.key === 'ArrowRight' ? Math.min(ts.length - 1, i + 1) : Math.max(0, ts[i] === now ? i - 1 : i);
    place(ts[next]);
    render();
  }
  else if (ev.key === '+' || ev.key === '=') stepSpeed(1);
  else if (ev.key === '-') stepSpeed(-1);
  else if (ev.key === 'f') { follow = !follow; followBox.checked = follow; }
  else if (ev.key === 'r') { place(t0); render(); }
  else if (ev.key >= '1' && ev.key <= '9') select(Number(ev.key) - 1);
});

// --- drawing -------------------------------------------------------------------------------
function resize() {
  const w = canvasHost.clientWidth || window.innerWidth;
  const h = canvasHost.clientHeight || window.innerHeight;
  renderer.setSize(w, h, false);
  renderer.domElement.style.width = '100%';
  renderer.domElement.style.height = '100%';
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
function render() {
  controls.update();
  renderer.render(scene, camera);
}
window.addEventListener('resize', () => { resize(); render(); });
function frame(wall) {
  if (playing) {
    if (wallLast !== null) {
      const next = now + ((wall - wallLast) / 1000) * playSpeed;
      place(next);
      if (next >= tEnd) setPlaying(false);
    }
    wallLast = wall;
  }
  render();
  requestAnimationFrame(frame);
}

// The camera looks at the first model at t = 0 from behind and above, a few arm lengths away;
// a world's camera frames every vehicle's start and every obstacle.
const start = vehicles[0].m.pose;
if (world) {
  const box = new THREE.Box3();
  for (const v of vehicles) box.expandByPoint(new THREE.Vector3(v.m.pose[0], v.m.pose[1], v.m.pose[2]));
  for (const o of obstacles) box.expandByObject(o);
  const c = box.getCenter(new THREE.Vector3());
  const r = Math.max(armM * 3, box.getSize(new THREE.Vector3()).length() / 2);
  controls.target.copy(c);
  camera.position.set(c.x - r * 1.2, c.y - r * 1.8, c.z + r * 1.0);
  followBox.checked = false;
} else {
  controls.target.set(start[0], start[1], start[2]);
  camera.position.set(start[0] - armM * 5, start[1] - armM * 7, start[2] + armM * 3.5);
}
resize();
select(0);
place(t0);
render();
requestAnimationFrame(frame);

window.quadsimReplay = {
  ready: true,
  duration,
  models: models.map((m) => m.name),
  /** Frame times, s (every stored sample's exact time). */
  frameTimes: (model) => Array.from((models.find((m) => m.name === model) || models[0]).times),
  /** Shows the replay at `t` (s), synchronously. */
  seek(t) { setPlaying(false); place(Number(t)); render(); return now; },
  /** The references drawn: each one's vehicle (null for one vehicle) and its points, earth
   * frame, m, as [x, y, z] triples. */
  references: references.map((r) => ({ vehicle: r.vehicle, points: Array.from(r.points) })),
  /** A world's vehicles, in its order (empty for one vehicle). */
  vehicles: [...new Set(models.filter((m) => m.vehicle !== undefined).map((m) => m.vehicle))],
  /** The drawn vehicle of `model` (in a world, its `vehicle`; the first if none is named):
   * earth-frame position (m) and q_earth_body [w, x, y, z]. */
  pose(model, vehicle) {
    const v = vehicle === undefined
      ? vehicles.find((x) => x.m.name === model) || vehicles.find((x) => x.m.model === model)
      : vehicles.find((x) => x.m.model === model && x.m.vehicle === vehicle);
    if (!v) throw new Error(`no model '${model}'${vehicle === undefined ? '' : ` vehicle '${vehicle}'`} in this replay; tracks: ${models.map((m) => m.name).join(', ')}`);
    const p = v.group.position;
    const q = v.group.quaternion;
    return { position: [p.x, p.y, p.z], quaternion: [q.w, q.x, q.y, q.z] };
  },
  /** How many rotor discs each vehicle has (the airframe's rotors, drawn with or without a body). */
  rotorCount: () => data.airframe.rotors.length,
  /** How many body meshes each vehicle has (its collision shapes). */
  shapeCount: () => data.airframe.shapes.length,
  /** How many obstacles are drawn. */
  obstacleCount: () => obstacles.length,
  /** The contacts ({model, vehicle, other, t_s, position}), and how many markers show now. */
  contacts: () => (data.contacts || []).slice(),
  contactsShown: () => contacts.filter((k) => k.dot.visible).length,
};
