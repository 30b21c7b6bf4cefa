// The 3D view of report.html (three.js r111): obstacles, the manikin's
// collision shapes posed at one configuration of a motion and coloured by
// their clearance, the sphere path, the task points and the gap region.
// World frame as in the study: mm, z up.
(function () {
  'use strict';
  const SKIN = new THREE.Color(0xe6c7a3), HAND = new THREE.Color(0xf0a868);
  // Clearance colour ramp, mm: penetration magenta, contact red, then orange, then the shape's own colour.
  const RAMP = [[-1, new THREE.Color(0xd61f69)], [0, new THREE.Color(0xf03c24)], [5, new THREE.Color(0xf59e0b)], [20, null]];

  function clearanceColor(c, base) {
    if (c === null || c === undefined) return base;
    if (c <= RAMP[0][0]) return RAMP[0][1];
    for (let i = 1; i < RAMP.length; ++i) {
      if (c <= RAMP[i][0]) {
        const a = RAMP[i - 1], b = RAMP[i];
        const t = (c - a[0]) / (b[0] - a[0]);
        return a[1].clone().lerp(b[1] || base, t);
      }
    }
    return base;
  }

  function geometry(entry) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(entry.positions, 3));
    g.setIndex(entry.indices);
    g.computeVertexNormals();
    g.computeBoundingSphere();
    return g;
  }

  function label(textValue, color) {
    const canvas = document.createElement('canvas');
    const ctx = canvas.getContext('2d');
    const font = '600 28px system-ui, sans-serif';
    ctx.font = font;
    canvas.width = Math.ceil(ctx.measureText(textValue).width) + 16;
    canvas.height = 40;
    ctx.font = font;
    ctx.fillStyle = 'rgba(255,255,255,0.85)';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.fillStyle = color;
    ctx.fillText(textValue, 8, 29);
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(canvas), depthTest: false, sizeAttenuation: false }));
    sprite.scale.set(0.0007 * canvas.width, 0.0007 * canvas.height, 1);
    sprite.center.set(-0.08, -0.3);
    sprite.renderOrder = 10;
    return sprite;
  }

  function Viewer(container, data, result) {
    this.data = data;
    this.result = result;
    this.container = container;
    const w = container.clientWidth || 800, h = container.clientHeight || 560;
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setSize(w, h);
    renderer.setClearColor(0xe9edf3);
    container.appendChild(renderer.domElement);
    this.renderer = renderer;
    const scene = new THREE.Scene();
    this.scene = scene;
    const camera = new THREE.PerspectiveCamera(40, w / h, 5, 50000);
    camera.up.set(0, 0, 1);
    this.camera = camera;
    scene.add(new THREE.HemisphereLight(0xffffff, 0xa0a4aa, 1.0));
    const sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(-1, -0.6, 1.6);
    scene.add(sun);
    camera.add(new THREE.PointLight(0xffffff, 0.25));
    scene.add(camera);

    // The floor, as a grid at z = 0.
    const grid = new THREE.GridHelper(4000, 40, 0xb9c1cc, 0xd3d8df);
    grid.rotation.x = Math.PI / 2;
    scene.add(grid);

    this.obstacleMaterial = new THREE.MeshStandardMaterial({ color: 0x8d96a3, roughness: 0.75, metalness: 0.05, side: THREE.DoubleSide, flatShading: true });
    this.edgeMaterial = new THREE.LineBasicMaterial({ color: 0x5b6472, transparent: true, opacity: 0.5 });
    this.obstacles = new THREE.Group();
    const self = this;
    data.obstacles.forEach(function (o) {
      const mesh = new THREE.Mesh(geometry(o), self.obstacleMaterial);
      mesh.matrixAutoUpdate = false;
      mesh.matrix.fromArray(o.matrix);
      mesh.name = o.name;
      const edgeGeometry = new THREE.EdgesGeometry(mesh.geometry, 30);
      if (edgeGeometry.attributes.position.count > 0) {  // smooth shapes have none
        mesh.add(new THREE.LineSegments(edgeGeometry, self.edgeMaterial));
      }
      self.obstacles.add(mesh);
    });
    scene.add(this.obstacles);

    this.shapes = data.shapes.map(function (s) {
      const base = s.hand ? HAND : SKIN;
      const mesh = new THREE.Mesh(geometry(s), new THREE.MeshStandardMaterial({ color: base.clone(), roughness: 0.8 }));
      mesh.userData.base = base;
      mesh.name = s.link;
      scene.add(mesh);
      return mesh;
    });

    this.addTaskMarks();
    this.trail = null;
    this.controls = new THREE.OrbitControls(camera, renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.screenSpacePanning = true;
    this.controls.addEventListener('change', function () { self.render(); });
    this.setSeeThrough(true);
    this.setMotion(0);
    this.frameAll();
    window.addEventListener('resize', function () { self.resize(); });
  }

  Viewer.prototype.addTaskMarks = function () {
    const scene = this.scene, data = this.data, result = this.result;
    const path = data.path || [];
    const marks = new THREE.Group();
    if (path.length >= 2) {
      const pts = path.map(function (p) { return new THREE.Vector3(p[0], p[1], p[2]); });
      marks.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: 0x1f6feb })));
      const dot = new THREE.SphereBufferGeometry(1.6, 10, 8), dotMat = new THREE.MeshBasicMaterial({ color: 0x1f6feb });
      pts.forEach(function (p) { const d = new THREE.Mesh(dot, dotMat); d.position.copy(p); marks.add(d); });
    }
    const sp = result.sphere_path || {};
    const points = [];
    if (sp.p_I) points.push(['p_I', sp.p_I, '#1a7f37']);
    if (result.p_T) points.push(['p_T', result.p_T, '#b25e09']);
    if (path.length) points.push(['p_N', path[path.length - 1], '#6e40c9']);
    const goal = sp.p_G || (result.task && result.task.goal);
    if (goal) points.push(['p_G', goal, '#cf222e']);
    const ball = new THREE.SphereBufferGeometry(4, 16, 12);
    points.forEach(function (p, i) {
      const m = new THREE.Mesh(ball, new THREE.MeshBasicMaterial({ color: p[2], depthTest: false, transparent: true, opacity: 0.9 }));
      m.renderOrder = 9;
      m.position.set(p[1][0], p[1][1], p[1][2]);
      const l = label(p[0], p[2]);
      l.position.copy(m.position);
      if (p[0] === 'p_N') l.center.set(1.08, 1.3);  // p_N sits on p_G: label it on the other side
      marks.add(m);
      marks.add(l);
      void i;
    });
    if (result.p_TS && result.p_NS) {
      const seg = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3().fromArray(result.p_TS), new THREE.Vector3().fromArray(result.p_NS)]),
        new THREE.LineDashedMaterial({ color: 0xb25e09, dashSize: 4, gapSize: 3 }));
      seg.computeLineDistances();
      marks.add(seg);
    }
    if (data.gap) {
      const g = new THREE.BoxBufferGeometry(data.gap.size[0], data.gap.size[1], data.gap.size[2]);
      const box = new THREE.Mesh(g, new THREE.MeshBasicMaterial({ color: 0x1a7f37, transparent: true, opacity: 0.16, depthWrite: false }));
      box.add(new THREE.LineSegments(new THREE.EdgesGeometry(g), new THREE.LineBasicMaterial({ color: 0x1a7f37 })));
      box.matrixAutoUpdate = false;
      box.matrix.fromArray(data.gap.matrix);
      marks.add(box);
      this.gapBox = box;
    }
    // The hand's reach: the ball the sphere path may not leave (sphere_path.reach_bound), faint.
    const reach = sp.reach_bound;
    if (reach && reach.radius > 0 && isFinite(reach.radius)) {
      const wire = new THREE.LineSegments(new THREE.WireframeGeometry(new THREE.SphereBufferGeometry(reach.radius, 24, 12)),
        new THREE.LineBasicMaterial({ color: 0x8250df, transparent: true, opacity: 0.12, depthWrite: false }));
      wire.position.fromArray(reach.center);
      marks.add(wire);
      this.reachBall = wire;
    }
    scene.add(marks);
    this.goal = goal ? new THREE.Vector3().fromArray(goal) : null;
  };

  Viewer.prototype.setSeeThrough = function (on) {
    const m = this.obstacleMaterial;
    m.transparent = on;
    m.opacity = on ? 0.35 : 1.0;
    m.depthWrite = !on;
    m.needsUpdate = true;
    this.render();
  };

  Viewer.prototype.setMotion = function (index) {
    this.motion = this.data.motions[index];
    this.motionIndex = index;
    if (this.trail) this.scene.remove(this.trail);
    const tips = this.motion.fingertip.map(function (p) { return new THREE.Vector3(p[0], p[1], p[2]); });
    this.trail = tips.length >= 2
      ? new THREE.Line(new THREE.BufferGeometry().setFromPoints(tips), new THREE.LineBasicMaterial({ color: 0xd61f69 }))
      : new THREE.Group();
    this.scene.add(this.trail);
    this.setFrame(Math.min(this.frame || 0, this.frames() - 1));
  };

  Viewer.prototype.frames = function () { return this.motion.poses.length; };

  Viewer.prototype.setFrame = function (k) {
    this.frame = k;
    const pose = this.motion.poses[k], clear = this.motion.clearance[k] || [];
    this.shapes.forEach(function (mesh, s) {
      const o = 7 * s;
      mesh.position.set(pose[o], pose[o + 1], pose[o + 2]);
      mesh.quaternion.set(pose[o + 3], pose[o + 4], pose[o + 5], pose[o + 6]);
      mesh.material.color.copy(clearanceColor(clear[s], mesh.userData.base));
    });
    this.render();
  };

  // Points the camera at `center` from the current direction, `distance` away.
  Viewer.prototype.look = function (center, distance, direction) {
    const dir = direction || this.camera.position.clone().sub(this.controls.target).normalize();
    this.controls.target.copy(center);
    this.camera.position.copy(center).addScaledVector(dir, distance);
    this.camera.near = Math.max(1, distance / 100);
    this.camera.far = distance * 100;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.render();
  };

  Viewer.prototype.frameAll = function () {
    // From each mesh's own bounding box: three r111's Box3.expandByObject turns empty geometry into NaN.
    const box = new THREE.Box3();
    const add = function (mesh) {
      mesh.updateMatrixWorld(true);
      mesh.geometry.computeBoundingBox();
      if (!mesh.geometry.boundingBox.isEmpty()) box.union(mesh.geometry.boundingBox.clone().applyMatrix4(mesh.matrixWorld));
    };
    this.obstacles.children.forEach(add);
    this.shapes.forEach(add);
    if (box.isEmpty()) box.set(new THREE.Vector3(-1000, -1000, 0), new THREE.Vector3(1000, 1000, 2000));
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const d = sphere.radius / Math.sin(this.camera.fov / 2 * Math.PI / 180) * 0.9;
    this.look(sphere.center, d, new THREE.Vector3(-0.55, -0.75, 0.45).normalize());
  };

  // The gap and the hand near it: the gap box (or p_G) seen from beside the
  // insertion direction, a few gap sizes away.
  Viewer.prototype.frameGap = function () {
    let center = this.goal ? this.goal.clone() : new THREE.Vector3();
    let size = 60;
    if (this.gapBox) {
      center = new THREE.Vector3().setFromMatrixPosition(this.gapBox.matrix);
      size = Math.max.apply(null, this.data.gap.size);
    }
    const dir = new THREE.Vector3(-0.6, -0.65, 0.45);
    const r = this.result;
    if (r.p_T && r.p_NS) {  // look across the insertion, slightly from above
      const ins = new THREE.Vector3().fromArray(r.p_NS).sub(new THREE.Vector3().fromArray(r.p_T)).normalize();
      const side = new THREE.Vector3().crossVectors(ins, new THREE.Vector3(0, 0, 1));
      if (side.lengthSq() > 1e-6) {
        side.normalize();
        // From the side the hand came from (p_I's), a little behind and well above: the hand does not hide the gap.
        const p_I = r.sphere_path && r.sphere_path.p_I;
        if (p_I && side.dot(new THREE.Vector3().fromArray(p_I).sub(center)) < 0) side.negate();
        dir.copy(side).addScaledVector(ins, -0.5).add(new THREE.Vector3(0, 0, 0.9));
      }
    }
    this.look(center, Math.max(250, 8 * size), dir.normalize());
  };

  Viewer.prototype.resize = function () {
    const w = this.container.clientWidth, h = this.container.clientHeight;
    if (!w || !h) return;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  };

  Viewer.prototype.render = function () {
    if (this.controls) this.renderer.render(this.scene, this.camera);
  };

  Viewer.clearanceColor = clearanceColor;
  window.NGViewer = Viewer;
})();
