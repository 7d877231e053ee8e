// The gaitlab walker viewer: plays an animation.json (include/gaitlab/io/animation.h) embedded
// in the page as <script type="application/json" id="gaitlab-animation">. Bundled with three.js
// into one IIFE by esbuild (viewer/package.json) and inlined by `gaitlab animate`, so the page
// needs no network. World frame: z up, x the direction of travel, the ramp tilted down along +x.
//
// Self-test hook (used by the headless-Chromium test): open the page with "#selftest" and it
// plays itself, then writes {ok, errors, webgl, t_first, t_last, frames} as JSON into
// <pre id="gaitlab-selftest">; with "#embed" (in an iframe of the report) it plays at once and
// posts the same object to the embedding page.
import {
  AmbientLight,
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  CapsuleGeometry,
  Color,
  CylinderGeometry,
  DoubleSide,
  FrontSide,
  DirectionalLight,
  GridHelper,
  Group,
  HemisphereLight,
  Mesh,
  MeshStandardMaterial,
  PerspectiveCamera,
  Quaternion,
  Scene,
  SphereGeometry,
  Vector3,
  WebGLRenderer,
} from 'three';

// The page's head script (io::error_capture_script) collects errors in window.gaitlabErrors.
const errors = window.gaitlabErrors || (window.gaitlabErrors = []);

function webglAvailable() {
  try {
    const c = document.createElement('canvas');
    return !!(c.getContext('webgl2') || c.getContext('webgl'));
  } catch (e) {
    return false;
  }
}

// three.js geometry of one shape, in the shape's frame (MuJoCo conventions: capsules and
// cylinders along z, sizes as half-extents / half-lengths).
function shapeGeometry(s) {
  const [a, b, c] = s.size;
  switch (s.kind) {
    case 'box':
      return new BoxGeometry(2 * a, 2 * b, 2 * c);
    case 'sphere':
      return new SphereGeometry(a, 24, 16);
    case 'capsule':
      return new CapsuleGeometry(a, 2 * b, 8, 16).rotateX(Math.PI / 2);
    case 'cylinder':
      return new CylinderGeometry(a, a, 2 * b, 24).rotateX(Math.PI / 2);
    case 'mesh': {
      const g = new BufferGeometry();
      g.setAttribute('position', new BufferAttribute(new Float32Array(s.vertices.flat()), 3));
      g.setIndex(s.faces.flat());
      g.computeVertexNormals();
      return g;
    }
    default:
      throw new Error('animation.json: unknown shape kind ' + s.kind);
  }
}

// Index k with times[k] <= t < times[k+1] (clamped), by bisection.
function frameIndex(times, t) {
  let lo = 0;
  let hi = times.length - 1;
  if (t <= times[0]) return 0;
  if (t >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

// The scene's size (m): the largest extent of the body positions and the shapes.
function sceneScale(anim) {
  let extent = 0;
  for (const body of anim.bodies) {
    for (const s of body.shapes) {
      const r = Math.hypot(...s.position) + Math.max(...s.size.map(Math.abs));
      extent = Math.max(extent, r);
    }
  }
  return Math.max(extent, 0.05);
}

// The position the camera follows at frame k: the mean of the body positions.
function centre(anim, k) {
  const p = [0, 0, 0];
  const poses = anim.poses[k];
  for (const q of poses) for (let i = 0; i < 3; ++i) p[i] += q[i] / poses.length;
  return p;
}

function drawTraces(canvas, anim, t) {
  const ctx = canvas.getContext('2d');
  const w = (canvas.width = canvas.clientWidth * (window.devicePixelRatio || 1));
  const h = (canvas.height = canvas.clientHeight * (window.devicePixelRatio || 1));
  ctx.clearRect(0, 0, w, h);
  const n = anim.traces.length;
  if (n === 0 || anim.times.length < 2) return;
  const t0 = anim.times[0];
  const t1 = anim.times[anim.times.length - 1];
  const left = 8;
  const right = w - 8;
  const band = h / n;
  const x = (tt) => left + ((tt - t0) / (t1 - t0)) * (right - left);
  ctx.font = `${Math.round(11 * (window.devicePixelRatio || 1))}px sans-serif`;
  anim.traces.forEach((trace, i) => {
    const finite = trace.values.filter((v) => v !== null && Number.isFinite(v));
    let lo = Math.min(...finite);
    let hi = Math.max(...finite);
    if (!(hi > lo)) {
      lo -= 1;
      hi += 1;
    }
    const top = i * band + 4;
    const bottom = (i + 1) * band - 4;
    const y = (v) => bottom - ((v - lo) / (hi - lo)) * (bottom - top);
    ctx.strokeStyle = '#ddd';
    ctx.beginPath();
    ctx.moveTo(left, bottom + 2);
    ctx.lineTo(right, bottom + 2);
    ctx.stroke();
    ctx.strokeStyle = `hsl(${(i * 67) % 360}, 60%, 40%)`;
    ctx.beginPath();
    let pen = false;
    trace.values.forEach((v, k) => {
      if (v === null || !Number.isFinite(v)) {
        pen = false;
        return;
      }
      if (pen) ctx.lineTo(x(anim.times[k]), y(v));
      else ctx.moveTo(x(anim.times[k]), y(v));
      pen = true;
    });
    ctx.stroke();
    ctx.fillStyle = '#333';
    ctx.fillText(`${trace.name}  [${lo.toPrecision(3)}, ${hi.toPrecision(3)}]`, left + 4, top + 12);
  });
  ctx.strokeStyle = '#c00';
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(x(t), 0);
  ctx.lineTo(x(t), h);
  ctx.stroke();
}

function main() {
  const source = document.getElementById('gaitlab-animation');
  if (!source) throw new Error('no <script id="gaitlab-animation"> in the page');
  const anim = JSON.parse(source.textContent);
  if (anim.format !== 'gaitlab-animation') throw new Error('not a gaitlab animation');
  const times = anim.times;
  const t0 = times[0];
  const t1 = times[times.length - 1];

  const view = document.getElementById('view');
  const tracesCanvas = document.getElementById('traces');
  const playButton = document.getElementById('play');
  const speedSelect = document.getElementById('speed');
  const slider = document.getElementById('time');
  const label = document.getElementById('clock');
  const webgl = webglAvailable();

  const scale = sceneScale(anim);
  const scene = new Scene();
  scene.background = new Color(0xf4f6f8);
  const camera = new PerspectiveCamera(40, 1, scale / 50, scale * 400);
  camera.up.set(0, 0, 1);
  scene.add(new HemisphereLight(0xffffff, 0x667788, 1.6));
  scene.add(new AmbientLight(0xffffff, 0.3));
  const sun = new DirectionalLight(0xffffff, 1.8);
  sun.position.set(1, -2, 3);
  scene.add(sun);

  // The ramp: a thin slab whose top face is the plane z = -x tan(slope), long enough for the
  // whole trajectory, with a grid on it so rolling and walking are visible.
  let xmin = Infinity;
  let xmax = -Infinity;
  for (const frame of anim.poses) {
    for (const q of frame) {
      xmin = Math.min(xmin, q[0]);
      xmax = Math.max(xmax, q[0]);
    }
  }
  if (!Number.isFinite(xmin)) {
    xmin = 0;
    xmax = 0;
  }
  const length = xmax - xmin + 8 * scale;
  const depth = 4 * scale;
  const thick = scale / 20;
  const ramp = new Group();
  const slab = new Mesh(
    new BoxGeometry(length, depth, thick),
    new MeshStandardMaterial({ color: 0xb9c2a5, roughness: 0.9 }),
  );
  slab.position.set(0, 0, -thick / 2);
  ramp.add(slab);
  const cells = Math.max(4, Math.round(length / (scale / 2)));
  const grid = new GridHelper(length, cells, 0x7a8266, 0x939b80);
  grid.rotation.x = Math.PI / 2;
  grid.position.z = 1e-4 * scale;
  grid.scale.set(1, 1, depth / length);
  ramp.add(grid);
  // Shift along the ramp's own x so the slab spans the trajectory, then tilt it about y.
  const mid = (xmin + xmax) / 2 / Math.cos(anim.ramp_slope);
  for (const child of ramp.children) child.position.x += mid;
  ramp.rotation.y = anim.ramp_slope;
  scene.add(ramp);

  const groups = anim.bodies.map((body) => {
    const g = new Group();
    for (const s of body.shapes) {
      const [r, gr, b, a] = s.rgba;
      const m = new Mesh(
        shapeGeometry(s),
        new MeshStandardMaterial({
          color: new Color(r, gr, b),
          transparent: a < 1,
          opacity: a,
          roughness: 0.6,
          side: s.kind === 'mesh' ? DoubleSide : FrontSide, // a mesh's winding is not checked
        }),
      );
      m.position.set(...s.position);
      const [qw, qx, qy, qz] = s.orientation;
      m.quaternion.set(qx, qy, qz, qw);
      g.add(m);
    }
    scene.add(g);
    return g;
  });

  let renderer = null;
  if (webgl) {
    renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    view.appendChild(renderer.domElement);
  } else {
    view.textContent = 'WebGL is not available in this browser: the 3D view is off; traces below.';
  }

  const qa = new Quaternion();
  const qb = new Quaternion();
  const target = new Vector3();
  const offset = new Vector3(0.4 * scale, -3.4 * scale, 0.9 * scale); // side view, a little above
  let t = t0;
  let playing = false;
  let frames = 0;

  function pose(tt) {
    const k = frameIndex(times, tt);
    const k1 = Math.min(k + 1, times.length - 1);
    const u = k1 > k ? Math.min(Math.max((tt - times[k]) / (times[k1] - times[k]), 0), 1) : 0;
    groups.forEach((g, i) => {
      const a = anim.poses[k][i];
      const b = anim.poses[k1][i];
      g.position.set(
        a[0] + u * (b[0] - a[0]),
        a[1] + u * (b[1] - a[1]),
        a[2] + u * (b[2] - a[2]),
      );
      qa.set(a[4], a[5], a[6], a[3]);
      qb.set(b[4], b[5], b[6], b[3]);
      g.quaternion.slerpQuaternions(qa, qb, u);
    });
    const c = centre(anim, k);
    target.set(c[0], c[1], c[2]);
  }

  function resize() {
    const w = Math.max(view.clientWidth, 100);
    const h = Math.max(view.clientHeight, 100);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    if (renderer) renderer.setSize(w, h, true);
  }

  function render() {
    pose(t);
    camera.position.copy(target).add(offset);
    camera.lookAt(target);
    if (renderer) renderer.render(scene, camera);
    drawTraces(tracesCanvas, anim, t);
    slider.value = String(Math.round(((t - t0) / Math.max(t1 - t0, 1e-12)) * 1000));
    label.textContent = `t = ${t.toFixed(3)} s / ${t1.toFixed(3)} s`;
    frames += 1;
  }

  // The playback clock: while playing, t runs at `speed` times the wall clock from an anchor
  // (re-set on play, seek and speed change), looping over [t0, t1]; frames only draw it, so a
  // slow renderer drops frames instead of slowing the walker down.
  let anchorWall = 0;
  let anchorT = t0;
  function anchor() {
    anchorWall = performance.now();
    anchorT = t;
  }
  function clock() {
    if (!playing) return t;
    const run = ((performance.now() - anchorWall) / 1000) * Number(speedSelect.value);
    const span = Math.max(t1 - t0, 1e-12);
    return t0 + ((anchorT - t0 + run) % span);
  }

  function tick() {
    t = clock();
    render();
    requestAnimationFrame(tick);
  }

  function setPlaying(on) {
    if (on && !playing) anchor();
    if (!on && playing) t = clock();
    playing = on;
    playButton.textContent = on ? 'Pause' : 'Play';
  }
  speedSelect.addEventListener('change', () => {
    t = clock();
    anchor();
  });
  slider.addEventListener('input', () => {
    t = t0 + (Number(slider.value) / 1000) * (t1 - t0);
    anchor();
    render();
  });
  window.addEventListener('resize', () => {
    resize();
    render();
  });
  document.addEventListener('keydown', (e) => {
    if (e.key === ' ') {
      setPlaying(!playing);
      e.preventDefault();
    }
  });

  resize();
  render();
  requestAnimationFrame(tick);

  window.gaitlabViewer = {
    time: () => t,
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    frames: () => frames,
  };

  // Self-test ("#selftest": the result goes into the page) and embedding ("#embed": the page
  // plays at once and reports the same result to the page embedding it, e.g. the report).
  const selftest = location.hash.includes('selftest');
  const embedded = location.hash.includes('embed');
  if (embedded) {
    document.body.classList.add('embed'); // compact layout (io::animation_page's CSS)
    resize();
    render();
  }
  if (selftest || embedded) {
    const first = t;
    setPlaying(true);
    setTimeout(() => {
      t = clock();
      render();
      const result = {
        type: 'gaitlab-viewer',
        title: anim.title,
        ok: errors.length === 0 && t !== first && frames > 2,
        errors,
        webgl,
        t_first: first,
        t_last: t,
        frames,
      };
      if (selftest) {
        const out = document.getElementById('gaitlab-selftest') || document.createElement('pre');
        out.id = 'gaitlab-selftest';
        out.textContent = JSON.stringify(result);
        document.body.appendChild(out);
      }
      if (embedded && window.parent !== window) window.parent.postMessage(result, '*');
    }, 1500);
  }
}

try {
  main();
} catch (e) {
  errors.push(String(e && e.message ? e.message : e));
  const out = document.createElement('pre');
  out.id = 'gaitlab-selftest';
  const result = { type: 'gaitlab-viewer', ok: false, errors };
  out.textContent = JSON.stringify(result);
  document.body.appendChild(out);
  if (window.parent !== window) window.parent.postMessage(result, '*');
  throw e;
}
