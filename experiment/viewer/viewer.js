// palpate view: the replay of one run in the browser, offline. The page holds
// three.js, its OrbitControls and the run's data (a JSON block written by
// experiment/run_view.cpp, arrays as base64 little-endian binary); nothing is
// fetched. World frame z up, metres, seconds, newtons.
//
// The URL's hash sets the state, so that a headless browser can take fixed
// pictures (experiment/headless_browser.cpp): #t=12.5 (or t=end, or
// t=busiest: the frame with the most contacts),
// color=time|force, view=iso|top|front|side, and object, reconstruction,
// cloud, hand, voxels = 0|1; figure=1 hides the controls but the colour bar;
// play=1 starts the replay.
// The page reports what went wrong in #palpate-errors and sets
// body[data-status] to "ready" once the first picture is drawn.
'use strict';

(function () {
  const errors = [];
  function reportError(text) {
    errors.push(String(text));
    const box = document.getElementById('palpate-errors');
    if (box) box.textContent = errors.join('\n');
    document.body.dataset.errors = String(errors.length);
  }
  window.addEventListener('error', (event) => reportError('error: ' + event.message));
  window.addEventListener('securitypolicyviolation', (event) => reportError('blocked a request for ' + event.blockedURI));
  window.addEventListener('unhandledrejection', (event) => reportError('unhandled rejection: ' + event.reason));
  const consoleError = console.error.bind(console);
  console.error = function (...args) {
    reportError(args.join(' '));
    consoleError(...args);
  };
  document.body.dataset.errors = '0';

  // --- the data ------------------------------------------------------------
  const data = JSON.parse(document.getElementById('palpate-data').textContent);
  function bytes(base64) {
    const text = atob(base64);
    const out = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) out[i] = text.charCodeAt(i);
    return out.buffer;
  }
  const f32 = (base64) => new Float32Array(bytes(base64));
  const u32 = (base64) => new Uint32Array(bytes(base64));
  const i32 = (base64) => new Int32Array(bytes(base64));

  // --- the state, from the hash ----------------------------------------------
  const hash = new URLSearchParams(window.location.hash.slice(1));
  const flag = (name, fallback) => (hash.has(name) ? hash.get(name) !== '0' : fallback);
  const state = {
    colorBy: hash.get('color') === 'force' ? 'force' : 'time',
    view: hash.get('view') || 'iso',
    show: {
      object: flag('object', true),
      reconstruction: flag('reconstruction', true),
      cloud: flag('cloud', true),
      hand: flag('hand', true),
      voxels: flag('voxels', false),
    },
    frame: 0,
    playing: false,
    speed: 1,
  };
  if (flag('figure', false)) document.body.classList.add('figure');

  // --- the scene -------------------------------------------------------------
  const container = document.getElementById('palpate-canvas');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.setClearColor(0xffffff, 1);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(0.5, -0.8, 1.5);
  scene.add(sun);
  const fill = new THREE.DirectionalLight(0xffffff, 0.25);
  fill.position.set(-1, 0.6, 0.4);
  scene.add(fill);

  const bounds = new THREE.Box3();
  function meshOf(block, color, opacity) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(f32(block.positions), 3));
    geometry.setIndex(new THREE.BufferAttribute(u32(block.indices), 1));
    geometry.computeVertexNormals();
    geometry.computeBoundingBox();
    const material = new THREE.MeshPhongMaterial({
      color, transparent: opacity < 1, opacity, side: THREE.DoubleSide, depthWrite: opacity >= 1, shininess: 20,
    });
    const mesh = new THREE.Mesh(geometry, material);
    mesh.renderOrder = 2;  // after the opaque hand and cloud, so that they show through
    return mesh;
  }
  const objectMesh = data.object ? meshOf(data.object, 0xa8adb5, 0.3) : null;
  if (objectMesh) { scene.add(objectMesh); bounds.union(objectMesh.geometry.boundingBox); }
  const reconstructionMesh = data.reconstruction ? meshOf(data.reconstruction, 0xe08a3c, 0.55) : null;
  if (reconstructionMesh) { scene.add(reconstructionMesh); bounds.union(reconstructionMesh.geometry.boundingBox); }

  // The cloud: samples in time order, drawn up to the current time.
  const cloud = data.cloud;
  const cloudPositions = f32(cloud.positions);
  const cloudTime = f32(cloud.t);
  const cloudForce = f32(cloud.force);
  const cloudLink = i32(cloud.link);
  const cloudGeometry = new THREE.BufferGeometry();
  cloudGeometry.setAttribute('position', new THREE.BufferAttribute(cloudPositions, 3));
  const cloudColors = new Float32Array(cloud.count * 3);
  cloudGeometry.setAttribute('color', new THREE.BufferAttribute(cloudColors, 3));
  const cloudPoints = new THREE.Points(cloudGeometry, new THREE.PointsMaterial({ size: 0.0035, vertexColors: THREE.VertexColors }));
  scene.add(cloudPoints);
  if (cloud.count > 0) { cloudGeometry.computeBoundingBox(); bounds.union(cloudGeometry.boundingBox); }

  // The current step's contacts: larger red points.
  const maxCurrent = 64;
  const currentGeometry = new THREE.BufferGeometry();
  const currentPositions = new Float32Array(maxCurrent * 3);
  currentGeometry.setAttribute('position', new THREE.BufferAttribute(currentPositions, 3));
  const currentPoints = new THREE.Points(currentGeometry, new THREE.PointsMaterial({ size: 0.009, color: 0xe00000 }));
  currentPoints.renderOrder = 3;
  currentPoints.material.depthTest = false;
  scene.add(currentPoints);

  // Viridis at 9 stops, for time and force.
  const viridis = [[0.267, 0.005, 0.329], [0.283, 0.141, 0.458], [0.254, 0.265, 0.530], [0.207, 0.372, 0.553],
    [0.164, 0.471, 0.558], [0.128, 0.567, 0.551], [0.135, 0.659, 0.518], [0.267, 0.749, 0.441],
    [0.478, 0.821, 0.318], [0.741, 0.873, 0.150], [0.993, 0.906, 0.144]];
  function colormap(u) {
    const x = Math.min(1, Math.max(0, u)) * (viridis.length - 1);
    const i = Math.min(viridis.length - 2, Math.floor(x));
    const f = x - i;
    return viridis[i].map((c, k) => c + f * (viridis[i + 1][k] - c));
  }
  const range = {
    time: [0, Math.max(data.run.sim_s, 1e-9)],
    force: [0, Math.max(data.cloud.force_scale_N, 1e-9)],
  };
  function colorCloud() {
    const values = state.colorBy === 'force' ? cloudForce : cloudTime;
    const [low, high] = range[state.colorBy];
    for (let i = 0; i < cloud.count; ++i) {
      const c = colormap((values[i] - low) / (high - low));
      cloudColors[3 * i] = c[0]; cloudColors[3 * i + 1] = c[1]; cloudColors[3 * i + 2] = c[2];
    }
    cloudGeometry.attributes.color.needsUpdate = true;
    drawColorBar();
  }
  function drawColorBar() {
    const canvas = document.getElementById('colorbar-canvas');
    const context = canvas.getContext('2d');
    for (let y = 0; y < canvas.height; ++y) {
      const c = colormap(1 - y / (canvas.height - 1));
      context.fillStyle = 'rgb(' + c.map((v) => Math.round(255 * v)).join(',') + ')';
      context.fillRect(0, y, canvas.width, 1);
    }
    const [low, high] = range[state.colorBy];
    const unit = state.colorBy === 'force' ? ' N' : ' s';
    document.getElementById('colorbar-title').textContent = state.colorBy === 'force' ? 'force' : 'time';
    document.getElementById('colorbar-high').textContent = high.toFixed(2) + unit + (state.colorBy === 'force' ? '+' : '');
    document.getElementById('colorbar-low').textContent = low.toFixed(2) + unit;
  }

  // The occupied voxels, one instance of a unit cube each.
  let voxels = null;
  if (data.voxels && data.voxels.count > 0) {
    const centers = f32(data.voxels.centers);
    const sizes = f32(data.voxels.sizes);
    voxels = new THREE.InstancedMesh(new THREE.BoxBufferGeometry(1, 1, 1),
      new THREE.MeshLambertMaterial({ color: 0xcc33aa, transparent: true, opacity: 0.35, depthWrite: false }), data.voxels.count);
    const matrix = new THREE.Matrix4();
    for (let i = 0; i < data.voxels.count; ++i) {
      matrix.makeScale(sizes[i], sizes[i], sizes[i]);
      matrix.setPosition(centers[3 * i], centers[3 * i + 1], centers[3 * i + 2]);
      voxels.setMatrixAt(i, matrix);
    }
    voxels.instanceMatrix.needsUpdate = true;
    scene.add(voxels);
  }

  // The robot: a group per link, its primitives in the link frame (URDF
  // cylinders run along z, three.js's along y).
  const frames = data.frames;
  const frameTime = frames ? f32(frames.t) : new Float32Array(0);
  const poses = frames ? f32(frames.poses) : new Float32Array(0);
  const bodies = data.links.length + 1;
  const hand = new THREE.Group();
  scene.add(hand);
  const linkGroups = [];
  const linkMaterials = [];
  const colors = { tactile: 0xd8c9a8, arm: 0x9a9ca3, touching: 0xe03030 };
  for (const link of data.links) {
    const group = new THREE.Group();
    const material = new THREE.MeshPhongMaterial({ color: link.tactile ? colors.tactile : colors.arm, shininess: 30 });
    for (const shape of link.shapes) {
      let geometry;
      if (shape.type === 'box') geometry = new THREE.BoxBufferGeometry(shape.size_m[0], shape.size_m[1], shape.size_m[2]);
      else if (shape.type === 'cylinder') {
        geometry = new THREE.CylinderBufferGeometry(shape.radius_m, shape.radius_m, shape.length_m, 20);
        geometry.rotateX(Math.PI / 2);
      } else geometry = new THREE.SphereBufferGeometry(shape.radius_m, 16, 12);
      const mesh = new THREE.Mesh(geometry, material);
      mesh.position.set(shape.xyz[0], shape.xyz[1], shape.xyz[2]);
      const q = shape.quaternion_xyzw;
      mesh.quaternion.set(q[0], q[1], q[2], q[3]);
      group.add(mesh);
    }
    group.matrixAutoUpdate = true;
    hand.add(group);
    linkGroups.push(group);
    linkMaterials.push(material);
  }

  // --- the replay ------------------------------------------------------------
  const slider = document.getElementById('time-slider');
  const frameCount = frames ? frames.count : 0;
  slider.max = String(Math.max(0, frameCount - 1));
  // The first sample at time > t (samples are in time order).
  function samplesUpTo(t) {
    let low = 0, high = cloud.count;
    while (low < high) {
      const mid = (low + high) >> 1;
      if (cloudTime[mid] <= t) low = mid + 1; else high = mid;
    }
    return low;
  }
  const stepTolerance_s = 0.0006;
  function currentTime() {
    return frameCount > 0 ? frameTime[state.frame] : data.run.sim_s;
  }
  function showFrame() {
    const t = currentTime();
    for (let b = 0; b < data.links.length && frameCount > 0; ++b) {
      const o = (state.frame * bodies + b) * 7;
      linkGroups[b].position.set(poses[o], poses[o + 1], poses[o + 2]);
      linkGroups[b].quaternion.set(poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]);
    }
    const end = samplesUpTo(t + stepTolerance_s);
    cloudGeometry.setDrawRange(0, end);
    // This step's contacts: the samples sensed within half a step of t.
    let n = 0;
    linkMaterials.forEach((m, i) => m.color.setHex(data.links[i].tactile ? colors.tactile : colors.arm));
    for (let i = end - 1; i >= 0 && cloudTime[i] >= t - stepTolerance_s && n < maxCurrent; --i, ++n) {
      currentPositions.set(cloudPositions.subarray(3 * i, 3 * i + 3), 3 * n);
      if (cloudLink[i] >= 0 && cloudLink[i] < linkMaterials.length) linkMaterials[cloudLink[i]].color.setHex(colors.touching);
    }
    currentGeometry.setDrawRange(0, n);
    currentGeometry.attributes.position.needsUpdate = true;
    slider.value = String(state.frame);
    document.getElementById('time-label').textContent =
      't = ' + t.toFixed(2) + ' s / ' + data.run.sim_s.toFixed(2) + ' s, ' + n + ' contact' + (n === 1 ? '' : 's') +
      ', ' + end + ' samples';
  }
  function frameAt(t) {
    let best = 0;
    for (let f = 0; f < frameCount; ++f) if (frameTime[f] <= t + 1e-6) best = f;
    return best;
  }

  // --- the camera --------------------------------------------------------------
  const camera = new THREE.PerspectiveCamera(35, window.innerWidth / window.innerHeight, 0.005, 50);
  camera.up.set(0, 0, 1);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  const directions = {
    iso: new THREE.Vector3(1.0, -1.3, 0.9), top: new THREE.Vector3(0.0, -0.0001, 1), front: new THREE.Vector3(0, -1, 0.12),
    side: new THREE.Vector3(1, 0, 0.12),
  };
  function setView(name) {
    const box = bounds.isEmpty() ? new THREE.Box3(new THREE.Vector3(-0.1, -0.1, -0.1), new THREE.Vector3(0.1, 0.1, 0.1)) : bounds;
    const center = box.getCenter(new THREE.Vector3());
    const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 0.01);
    const distance = radius / Math.sin(THREE.MathUtils ? THREE.MathUtils.degToRad(camera.fov / 2) : (camera.fov / 2) * Math.PI / 180);
    const direction = (directions[name] || directions.iso).clone().normalize();
    camera.position.copy(center).addScaledVector(direction, distance * 1.05);
    camera.near = distance / 100;
    camera.far = distance * 10;
    camera.updateProjectionMatrix();
    controls.target.copy(center);
    controls.update();
  }

  // --- the controls ------------------------------------------------------------
  function applyVisibility() {
    if (objectMesh) objectMesh.visible = state.show.object;
    if (reconstructionMesh) reconstructionMesh.visible = state.show.reconstruction;
    cloudPoints.visible = state.show.cloud;
    currentPoints.visible = state.show.cloud || state.show.hand;
    hand.visible = state.show.hand;
    if (voxels) voxels.visible = state.show.voxels;
  }
  for (const name of Object.keys(state.show)) {
    const box = document.getElementById('show-' + name);
    if (!box) continue;
    box.checked = state.show[name];
    box.addEventListener('change', () => { state.show[name] = box.checked; applyVisibility(); render(); });
  }
  if (!objectMesh) document.getElementById('show-object').parentElement.style.display = 'none';
  if (!reconstructionMesh) document.getElementById('show-reconstruction').parentElement.style.display = 'none';
  if (!voxels) document.getElementById('show-voxels').parentElement.style.display = 'none';
  if (!frames) document.getElementById('show-hand').parentElement.style.display = 'none';
  for (const radio of document.querySelectorAll('input[name=color-by]')) {
    radio.checked = radio.value === state.colorBy;
    radio.addEventListener('change', () => { state.colorBy = radio.value; colorCloud(); render(); });
  }
  document.getElementById('view-select').value = state.view;
  document.getElementById('view-select').addEventListener('change', (e) => { setView(e.target.value); render(); });
  slider.addEventListener('input', () => { state.frame = Number(slider.value); lastTick = null; showFrame(); render(); });
  const playButton = document.getElementById('play');
  playButton.addEventListener('click', () => {
    if (!state.playing && state.frame >= frameCount - 1) state.frame = 0;
    state.playing = !state.playing;
    playButton.textContent = state.playing ? 'pause' : 'play';
    if (state.playing) requestAnimationFrame(tick);
  });
  document.getElementById('speed').addEventListener('change', (e) => { state.speed = Number(e.target.value); });

  // Drawn on demand (a change of view, time or toggle) and on every frame only
  // while playing: a still page costs nothing, and a headless browser's
  // virtual time runs through it at once.
  function render() { renderer.render(scene, camera); }
  controls.addEventListener('change', render);
  // The replay's own clock: re-read from the frame each tick, a display
  // refreshing faster than the 50 Hz frames would never reach the next one.
  let lastTick = null, playTime = 0;
  function tick(now) {
    if (!state.playing || frameCount === 0) { lastTick = null; return; }
    if (lastTick === null) playTime = currentTime();
    else {
      playTime = Math.min(playTime + state.speed * (now - lastTick) / 1000, frameTime[frameCount - 1]);
      const t = playTime;
      let f = state.frame;
      while (f + 1 < frameCount && frameTime[f + 1] <= t) ++f;
      state.frame = f;
      if (f >= frameCount - 1) { state.playing = false; playButton.textContent = 'play'; }
      showFrame();
      render();
    }
    lastTick = now;
    requestAnimationFrame(tick);
  }
  window.addEventListener('resize', () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
    render();
  });

  // --- start ---------------------------------------------------------------------
  const info = data.run;
  document.getElementById('run-title').textContent = info.title;
  document.getElementById('run-details').textContent = info.details;
  // The frame with the most contacts (the earliest of ties).
  function busiestFrame() {
    let best = 0, most = -1;
    for (let f = 0; f < frameCount; ++f) {
      const n = samplesUpTo(frameTime[f] + stepTolerance_s) - samplesUpTo(frameTime[f] - stepTolerance_s);
      if (n > most) { most = n; best = f; }
    }
    return best;
  }
  const tHash = hash.get('t');
  const lastFrame = Math.max(0, frameCount - 1);
  state.frame = tHash === 'end' || tHash === null ? lastFrame : tHash === 'busiest' ? busiestFrame() : frameAt(Number(tHash));
  colorCloud();
  applyVisibility();
  setView(state.view);
  showFrame();
  render();
  document.body.dataset.status = 'ready';
  if (flag('play', false)) playButton.click();
})();
