// laserslam report page: map (tiled image pyramid), vector layers, charts, time line, metrics,
// and the live view of a running job (--serve). Plain JS, no dependencies; the data is the JSON
// block #laserslam-data (docs/report.md describes it). window.laserslamReport is the page's API
// for the browser tests (tests/browser/).
(function () {
  'use strict';

  const api = (window.laserslamReport = { panels: [], errors: [], live: null });
  window.addEventListener('error', (e) => api.errors.push(String(e.message)));
  window.addEventListener('unhandledrejection', (e) => api.errors.push(String(e.reason)));

  const ROLE_COLORS = { estimate: '#d01e1e', odometry: '#3257dc', truth: '#149628', reference: '#149628', other: '#8a3ab9' };
  // Runs after the first in a shared view get their own hues.
  const RUN_COLORS = ['#d01e1e', '#e07b00', '#008b8b', '#8a3ab9', '#b8860b', '#c71585'];
  const LINE_COLORS = ['#d01e1e', '#3257dc', '#149628', '#e07b00', '#8a3ab9', '#008b8b'];
  const UNKNOWN = 255;

  function el(tag, attrs, ...children) {
    const node = document.createElement(tag);
    for (const [key, value] of Object.entries(attrs || {})) {
      if (key === 'class') node.className = value;
      else if (key === 'text') node.textContent = value;
      else node.setAttribute(key, value);
    }
    for (const child of children) if (child) node.append(child);
    return node;
  }

  function formatNumber(value) {
    if (value === null || value === undefined) return '–';
    if (typeof value !== 'number') return String(value);
    if (Number.isInteger(value)) return String(value);
    const magnitude = Math.abs(value);
    if (magnitude >= 1000) return value.toFixed(1);
    if (magnitude >= 1) return value.toFixed(3);
    return value.toPrecision(3);
  }

  async function decodePng(base64) {
    const response = await fetch('data:image/png;base64,' + base64);
    return createImageBitmap(await response.blob());
  }

  // ---------------------------------------------------------------- map layers
  // A map as tiles of a pyramid: level 0 holds the cells, level k 2^k cells per texel.
  async function loadMap(map) {
    const levels = await Promise.all(
      map.levels.map(async (level) => ({
        factor: level.factor,
        tiles: await Promise.all(level.tiles.map(async (t) => ({ x: t.x, y: t.y, w: t.w, h: t.h, bitmap: await decodePng(t.png) }))),
      }))
    );
    return { kind: 'static', meta: map, resolution: map.resolution_m, levels };
  }

  const probe = document.createElement('canvas');
  probe.width = probe.height = 1;
  const probeContext = probe.getContext('2d', { willReadFrequently: true });

  function pixelOf(bitmap, x, y) {
    probeContext.clearRect(0, 0, 1, 1);
    probeContext.drawImage(bitmap, x, y, 1, 1, 0, 0, 1, 1);
    return probeContext.getImageData(0, 0, 1, 1).data;
  }

  // The cell byte (254·p, or 255 unknown) from a tile pixel (report_map.cc's colours).
  function cellByte(rgba) {
    if (rgba[0] !== rgba[2]) return UNKNOWN;
    return 254 - rgba[0];
  }

  function describeCell(byte, meta) {
    if (byte === UNKNOWN) return 'unknown';
    const p = byte / 254;
    const state = p > meta.occupied_probability ? 'occupied' : p < meta.free_probability ? 'free' : 'uncertain';
    return 'p(occupied) ' + p.toFixed(3) + ' (' + state + ')';
  }

  // Static map: the cell under a world point, from level 0.
  function staticCellAt(map, wx, wy) {
    const meta = map.meta;
    const px = Math.floor((wx - meta.origin_m[0]) / meta.resolution_m);
    const py = meta.height - 1 - Math.floor((wy - meta.origin_m[1]) / meta.resolution_m);
    if (px < 0 || py < 0 || px >= meta.width || py >= meta.height) return null;
    const tile = map.levels[0].tiles.find((t) => px >= t.x && px < t.x + t.w && py >= t.y && py < t.y + t.h);
    if (!tile) return null;
    return cellByte(pixelOf(tile.bitmap, px - tile.x, py - tile.y));
  }

  function drawStaticMap(ctx, view, map) {
    const meta = map.meta;
    const cellsPerPixel = 1 / (view.scale * meta.resolution_m);
    let index = 0;
    while (index + 1 < map.levels.length && map.levels[index + 1].factor <= cellsPerPixel) index += 1;
    const level = map.levels[index];
    const cell = meta.resolution_m * level.factor * view.scale; // screen px per texel
    const left = view.toScreenX(meta.origin_m[0]);
    const top = view.toScreenY(meta.origin_m[1] + meta.height * meta.resolution_m);
    for (const tile of level.tiles) {
      const x = left + tile.x * cell;
      const y = top + tile.y * cell;
      const w = tile.w * cell;
      const h = tile.h * cell;
      if (x > view.width || y > view.height || x + w < 0 || y + h < 0) continue;
      ctx.drawImage(tile.bitmap, x, y, w, h);
    }
  }

  // ---------------------------------------------------------------- the map view
  class MapView {
    constructor(container) {
      this.root = el('div', { class: 'view' });
      this.mapCanvas = el('canvas', { class: 'map' });
      this.overlayCanvas = el('canvas', { class: 'overlay' });
      this.tip = el('div', { class: 'tip' });
      this.scalebar = el('div', { class: 'scalebar' });
      this.status = el('div', { class: 'status' });
      this.status.style.display = 'none';
      this.root.append(this.mapCanvas, this.overlayCanvas, this.tip, this.scalebar, this.status);
      container.append(this.root);
      this.maps = [];
      this.layers = [];
      this.scale = 20; // screen px per metre
      this.cx = 0;
      this.cy = 0;
      this.width = 1;
      this.height = 1;
      this.pending = false;
      this.drawn = {}; // layer name -> vertices drawn last frame (tests)
      this.lastDrawMs = 0;
      this.resize();
      new ResizeObserver(() => { this.resize(); this.draw(); }).observe(this.root);
      this.bindEvents();
    }

    resize() {
      const ratio = window.devicePixelRatio || 1;
      this.width = Math.max(1, Math.round(this.root.clientWidth * ratio));
      this.height = Math.max(1, Math.round(this.root.clientHeight * ratio));
      for (const canvas of [this.mapCanvas, this.overlayCanvas]) {
        canvas.width = this.width;
        canvas.height = this.height;
      }
      this.ratio = ratio;
    }

    toScreenX(wx) { return (wx - this.cx) * this.scale + this.width / 2; }
    toScreenY(wy) { return this.height / 2 - (wy - this.cy) * this.scale; }
    toWorld(sx, sy) { return [(sx - this.width / 2) / this.scale + this.cx, (this.height / 2 - sy) / this.scale + this.cy]; }

    // World box [x0, y0, x1, y1] of everything shown.
    bounds() {
      const box = [Infinity, Infinity, -Infinity, -Infinity];
      const grow = (x, y) => { box[0] = Math.min(box[0], x); box[1] = Math.min(box[1], y); box[2] = Math.max(box[2], x); box[3] = Math.max(box[3], y); };
      for (const map of this.maps) {
        const b = map.bounds();
        if (b) { grow(b[0], b[1]); grow(b[2], b[3]); }
      }
      for (const layer of this.layers) if (layer.bounds) { const b = layer.bounds(); if (b) { grow(b[0], b[1]); grow(b[2], b[3]); } }
      return Number.isFinite(box[0]) ? box : [-10, -10, 10, 10];
    }

    fit() {
      const b = this.bounds();
      const w = Math.max(b[2] - b[0], 1e-3);
      const h = Math.max(b[3] - b[1], 1e-3);
      this.scale = 0.95 * Math.min(this.width / w, this.height / h);
      this.cx = (b[0] + b[2]) / 2;
      this.cy = (b[1] + b[3]) / 2;
      this.requestDraw();
    }

    // One map cell per screen pixel, the first map's cells on whole pixels (tests read them back).
    fitOneToOne() {
      const map = this.maps.find((m) => m.visible) || this.maps[0];
      if (!map) return;
      const meta = map.meta;
      this.scale = 1 / meta.resolution_m;
      const left = Math.round((this.width - meta.width) / 2);
      const top = Math.round((this.height - meta.height) / 2);
      this.cx = meta.origin_m[0] + (this.width / 2 - left) / this.scale;
      this.cy = meta.origin_m[1] + meta.height * meta.resolution_m - (this.height / 2 - top) / this.scale;
      this.draw();
      return { left, top, width: meta.width, height: meta.height };
    }

    requestDraw() {
      if (this.pending) return;
      this.pending = true;
      requestAnimationFrame(() => { this.pending = false; this.draw(); });
    }

    draw() {
      const start = performance.now();
      const map = this.mapCanvas.getContext('2d');
      map.setTransform(1, 0, 0, 1, 0, 0);
      map.clearRect(0, 0, this.width, this.height);
      map.imageSmoothingEnabled = false;
      for (const m of this.maps) if (m.visible) m.draw(map, this);
      const overlay = this.overlayCanvas.getContext('2d');
      overlay.setTransform(1, 0, 0, 1, 0, 0);
      overlay.clearRect(0, 0, this.width, this.height);
      this.drawn = {};
      for (const layer of this.layers) {
        if (!layer.visible) continue;
        overlay.save();
        this.drawn[layer.name] = layer.draw(overlay, this) || 0;
        overlay.restore();
      }
      this.updateScalebar();
      this.lastDrawMs = performance.now() - start;
    }

    worldTransform(ctx) {
      ctx.setTransform(this.scale, 0, 0, -this.scale, this.width / 2 - this.cx * this.scale, this.height / 2 + this.cy * this.scale);
    }

    updateScalebar() {
      const metresPer100 = 100 / this.scale * this.ratio;
      const nice = Math.pow(10, Math.floor(Math.log10(metresPer100)));
      const step = [1, 2, 5, 10].map((f) => f * nice).find((v) => v >= metresPer100 * 0.5) || nice;
      this.scalebar.textContent = '▬ ' + formatNumber(step) + ' m = ' + Math.round(step * this.scale / this.ratio) + ' px';
    }

    bindEvents() {
      let drag = null;
      const local = (e) => { const r = this.root.getBoundingClientRect(); return [(e.clientX - r.left) * this.ratio, (e.clientY - r.top) * this.ratio]; };
      this.root.addEventListener('pointerdown', (e) => {
        drag = { at: local(e), cx: this.cx, cy: this.cy };
        this.root.classList.add('dragging');
        this.root.setPointerCapture(e.pointerId);
      });
      this.root.addEventListener('pointerup', () => { drag = null; this.root.classList.remove('dragging'); });
      this.root.addEventListener('pointermove', (e) => {
        const [sx, sy] = local(e);
        if (drag) {
          this.cx = drag.cx - (sx - drag.at[0]) / this.scale;
          this.cy = drag.cy + (sy - drag.at[1]) / this.scale;
          this.tip.style.display = 'none';
          this.requestDraw();
          return;
        }
        this.hover(sx, sy, e);
      });
      this.root.addEventListener('pointerleave', () => { this.tip.style.display = 'none'; });
      this.root.addEventListener('wheel', (e) => {
        e.preventDefault();
        const [sx, sy] = local(e);
        const [wx, wy] = this.toWorld(sx, sy);
        this.scale *= Math.exp(-e.deltaY * 0.0015);
        this.scale = Math.min(Math.max(this.scale, 1e-3), 1e4);
        this.cx = wx - (sx - this.width / 2) / this.scale;
        this.cy = wy - (this.height / 2 - sy) / this.scale;
        this.requestDraw();
      }, { passive: false });
      this.root.addEventListener('dblclick', () => this.fit());
    }

    hover(sx, sy, e) {
      const [wx, wy] = this.toWorld(sx, sy);
      const lines = ['x ' + wx.toFixed(2) + ' m, y ' + wy.toFixed(2) + ' m'];
      for (const map of this.maps) {
        if (!map.visible) continue;
        const byte = map.cellAt(wx, wy);
        if (byte !== null) lines.push(map.name + ': ' + describeCell(byte, map.meta));
      }
      let best = null;
      for (const layer of this.layers) {
        if (!layer.visible || !layer.nearest) continue;
        const hit = layer.nearest(sx, sy, this);
        if (hit && (!best || hit.distance < best.distance)) best = hit;
      }
      if (best && best.distance < 10 * this.ratio) lines.push(...best.lines);
      this.tip.textContent = lines.join('\n');
      const r = this.root.getBoundingClientRect();
      this.tip.style.left = Math.min(e.clientX - r.left + 14, r.width - 240) + 'px';
      this.tip.style.top = (e.clientY - r.top + 14) + 'px';
      this.tip.style.display = 'block';
    }

    // Pans by `step` px per frame for `frames` frames; frame intervals and draw times in ms.
    benchmarkPan(frames, step) {
      return new Promise((resolve) => {
        const intervals = [];
        const draws = [];
        let last = null;
        let count = 0;
        const tick = (now) => {
          if (last !== null) intervals.push(now - last);
          last = now;
          this.cx += (step || 8) / this.scale;
          this.draw();
          draws.push(this.lastDrawMs);
          count += 1;
          if (count <= frames) requestAnimationFrame(tick);
          else resolve({ intervals, draws });
        };
        requestAnimationFrame(tick);
      });
    }
  }

  // ---------------------------------------------------------------- vector layers
  function trajectoryLayer(trajectory, color) {
    const path = new Path2D();
    const n = trajectory.x.length;
    for (let i = 0; i < n; i += 1) {
      if (i === 0) path.moveTo(trajectory.x[i], trajectory.y[i]);
      else path.lineTo(trajectory.x[i], trajectory.y[i]);
    }
    return {
      name: trajectory.label || trajectory.name,
      color,
      visible: true,
      trajectory,
      bounds() {
        if (!n) return null;
        return [Math.min(...trajectory.x), Math.min(...trajectory.y), Math.max(...trajectory.x), Math.max(...trajectory.y)];
      },
      draw(ctx, view) {
        view.worldTransform(ctx);
        ctx.strokeStyle = color;
        ctx.lineWidth = 1.6 * view.ratio / view.scale;
        ctx.lineJoin = 'round';
        ctx.stroke(path);
        return n;
      },
      nearest(sx, sy, view) {
        let best = null;
        const stride = Math.max(1, Math.floor(n / 20000));
        for (let i = 0; i < n; i += stride) {
          const d = Math.hypot(view.toScreenX(trajectory.x[i]) - sx, view.toScreenY(trajectory.y[i]) - sy);
          if (!best || d < best.distance) best = { distance: d, i };
        }
        if (!best) return null;
        const i = best.i;
        return { distance: best.distance + 4, lines: [this.name + ' #' + i + ': t ' + trajectory.t[i].toFixed(2) + ' s, θ ' + (trajectory.theta[i] * 180 / Math.PI).toFixed(1) + '°'] };
      },
    };
  }

  function pointLayer(set) {
    return {
      name: set.label || set.name,
      color: set.color,
      visible: true,
      bounds() {
        if (!set.points.length) return null;
        const xs = set.points.map((p) => p.x);
        const ys = set.points.map((p) => p.y);
        return [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)];
      },
      draw(ctx, view) {
        ctx.lineWidth = 1.2 * view.ratio;
        for (const p of set.points) {
          const x = view.toScreenX(p.x);
          const y = view.toScreenY(p.y);
          if (p.reference) {
            ctx.strokeStyle = '#555';
            ctx.beginPath();
            ctx.moveTo(x, y);
            ctx.lineTo(view.toScreenX(p.reference[0]), view.toScreenY(p.reference[1]));
            ctx.stroke();
            ctx.strokeRect(view.toScreenX(p.reference[0]) - 3 * view.ratio, view.toScreenY(p.reference[1]) - 3 * view.ratio, 6 * view.ratio, 6 * view.ratio);
          }
          ctx.fillStyle = set.color;
          ctx.beginPath();
          ctx.arc(x, y, 4 * view.ratio, 0, 2 * Math.PI);
          ctx.fill();
        }
        return set.points.length;
      },
      nearest(sx, sy, view) {
        let best = null;
        for (const p of set.points) {
          const d = Math.hypot(view.toScreenX(p.x) - sx, view.toScreenY(p.y) - sy);
          if (!best || d < best.distance) best = { distance: d, p };
        }
        if (!best) return null;
        const p = best.p;
        const lines = [set.name + ' ' + p.label + ': x ' + p.x.toFixed(3) + ', y ' + p.y.toFixed(3)];
        for (const [k, v] of p.details) lines.push('  ' + k + ': ' + v);
        return { distance: best.distance, lines };
      },
    };
  }

  function shapesLayer(shapes) {
    const path = new Path2D();
    let vertices = 0;
    for (const flat of shapes.polylines) {
      for (let i = 0; i + 1 < flat.length; i += 2) {
        if (i === 0) path.moveTo(flat[i], flat[i + 1]);
        else path.lineTo(flat[i], flat[i + 1]);
        vertices += 1;
      }
      if (shapes.closed) path.closePath();
    }
    return {
      name: shapes.label || shapes.name,
      color: shapes.color,
      visible: true,
      draw(ctx, view) {
        view.worldTransform(ctx);
        ctx.strokeStyle = shapes.color;
        ctx.lineWidth = 1.4 * view.ratio / view.scale;
        ctx.stroke(path);
        return vertices;
      },
    };
  }

  // Loop closures: a line from the node's pose to the pose its match implies. Accepted ones and
  // those the back end's robust loss down-weighted (accepted: false) are separate layers.
  const CLOSURE_COLORS = { accepted: '#c00', down: '#f08c00' };
  const closureColor = (e) => (e.accepted === false ? CLOSURE_COLORS.down : CLOSURE_COLORS.accepted);

  function loopClosureLayer(events, accepted) {
    const closures = events.filter((e) => e.kind === 'loop_closure' && e.pose && e.matched && (e.accepted !== false) === accepted);
    if (!closures.length) return null;
    const color = accepted ? CLOSURE_COLORS.accepted : CLOSURE_COLORS.down;
    return {
      name: accepted ? 'loop closures' : 'loop closures (down-weighted)',
      color,
      visible: true,
      draw(ctx, view) {
        ctx.strokeStyle = color;
        ctx.fillStyle = color;
        ctx.lineWidth = 1.5 * view.ratio;
        ctx.setLineDash(accepted ? [] : [4 * view.ratio, 3 * view.ratio]);
        for (const e of closures) {
          const a = [view.toScreenX(e.pose[0]), view.toScreenY(e.pose[1])];
          const b = [view.toScreenX(e.matched[0]), view.toScreenY(e.matched[1])];
          ctx.beginPath();
          ctx.moveTo(a[0], a[1]);
          ctx.lineTo(b[0], b[1]);
          ctx.stroke();
          ctx.beginPath();
          ctx.arc(a[0], a[1], 3 * view.ratio, 0, 2 * Math.PI);
          ctx.arc(b[0], b[1], 3 * view.ratio, 0, 2 * Math.PI);
          ctx.fill();
        }
        ctx.setLineDash([]);
        return closures.length;
      },
      nearest(sx, sy, view) {
        let best = null;
        for (const e of closures) {
          const d = Math.hypot(view.toScreenX(e.pose[0]) - sx, view.toScreenY(e.pose[1]) - sy);
          if (!best || d < best.distance) best = { distance: d, e };
        }
        if (!best) return null;
        const e = best.e;
        const shift = Math.hypot(e.matched[0] - e.pose[0], e.matched[1] - e.pose[1]);
        return { distance: best.distance, lines: ['loop closure at t ' + e.t.toFixed(2) + ' s' + (e.label ? ': ' + e.label : ''), 'node to match: ' + shift.toFixed(3) + ' m'] };
      },
    };
  }

  // The pose of a trajectory at time t (linear between poses).
  function poseAt(trajectory, t) {
    const ts = trajectory.t;
    if (!ts.length) return null;
    let lo = 0;
    let hi = ts.length - 1;
    if (t <= ts[0]) return [trajectory.x[0], trajectory.y[0], trajectory.theta[0]];
    if (t >= ts[hi]) return [trajectory.x[hi], trajectory.y[hi], trajectory.theta[hi]];
    while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (ts[mid] <= t) lo = mid; else hi = mid; }
    const f = (t - ts[lo]) / Math.max(ts[hi] - ts[lo], 1e-12);
    return [trajectory.x[lo] + f * (trajectory.x[hi] - trajectory.x[lo]), trajectory.y[lo] + f * (trajectory.y[hi] - trajectory.y[lo]), trajectory.theta[lo]];
  }

  function poseMarker(ctx, view, pose, color, size) {
    if (!pose) return;
    const x = view.toScreenX(pose[0]);
    const y = view.toScreenY(pose[1]);
    const s = (size || 9) * view.ratio;
    const c = Math.cos(pose[2]);
    const d = Math.sin(pose[2]);
    ctx.fillStyle = color;
    ctx.strokeStyle = '#fff';
    ctx.lineWidth = 1.5 * view.ratio;
    ctx.beginPath();
    ctx.moveTo(x + s * c, y - s * d);
    ctx.lineTo(x - 0.6 * s * c + 0.5 * s * d, y + 0.6 * s * d + 0.5 * s * c);
    ctx.lineTo(x - 0.6 * s * c - 0.5 * s * d, y + 0.6 * s * d - 0.5 * s * c);
    ctx.closePath();
    ctx.fill();
    ctx.stroke();
  }

  // ---------------------------------------------------------------- charts
  function chart(series, options) {
    const box = el('div', { class: 'chart' + (series.timeline ? ' timeline' : '') });
    const canvas = el('canvas');
    const tip = el('div', { class: 'tip' });
    box.append(canvas, tip);
    const state = { cursor: null, events: (options && options.events) || [], onTime: options && options.onTime };
    const lines = series.lines.map((line, i) => ({ ...line, color: LINE_COLORS[i % LINE_COLORS.length] }));
    let xs = [];
    let ys = [];
    for (const line of lines) { xs = xs.concat(line.x.filter((v) => v !== null)); ys = ys.concat(line.y.filter((v) => v !== null)); }
    for (const e of state.events) xs.push(e.t);
    const range = (v) => (v.length ? [Math.min(...v), Math.max(...v)] : [0, 1]);
    const [x0, x1raw] = series.bars ? [-0.5, Math.max(...lines.map((l) => l.y.length), 1) - 0.5] : range(xs);
    const x1 = x1raw > x0 ? x1raw : x0 + 1;
    let [y0, y1] = range(ys);
    y0 = Math.min(0, y0);
    if (y1 <= y0) y1 = y0 + 1;
    const pad = { l: 46, r: 8, t: 18, b: 30 };
    // Log times are seconds since 1970: the axis counts from the first.
    const shift = !series.bars && x0 > 1e5 ? x0 : 0;
    const geometry = () => {
      const ratio = window.devicePixelRatio || 1;
      const w = canvas.clientWidth * ratio;
      const h = canvas.clientHeight * ratio;
      return { ratio, w, h, px: (x) => (pad.l * ratio) + (x - x0) / (x1 - x0) * (w - (pad.l + pad.r) * ratio), py: (y) => h - pad.b * ratio - (y - y0) / (y1 - y0) * (h - (pad.t + pad.b) * ratio) };
    };
    const draw = () => {
      const g = geometry();
      if (canvas.width !== g.w || canvas.height !== g.h) { canvas.width = g.w; canvas.height = g.h; }
      const ctx = canvas.getContext('2d');
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.clearRect(0, 0, g.w, g.h);
      ctx.font = (11 * g.ratio) + 'px sans-serif';
      ctx.fillStyle = '#222';
      ctx.fillText(series.title, pad.l * g.ratio, 12 * g.ratio);
      ctx.strokeStyle = '#999';
      ctx.lineWidth = g.ratio;
      ctx.beginPath();
      ctx.moveTo(g.px(x0), g.py(y1));
      ctx.lineTo(g.px(x0), g.py(y0));
      ctx.lineTo(g.px(x1), g.py(y0));
      ctx.stroke();
      ctx.fillStyle = '#555';
      ctx.textAlign = 'right';
      ctx.fillText(formatNumber(y1), (pad.l - 3) * g.ratio, g.py(y1) + 4 * g.ratio);
      ctx.fillText(formatNumber(y0), (pad.l - 3) * g.ratio, g.py(y0));
      ctx.textAlign = 'left';
      ctx.fillText(series.x_label + (series.bars ? '' : ': ' + formatNumber(x0 - shift) + ' – ' + formatNumber(x1 - shift) + (shift ? ' after ' + formatNumber(shift) : '')), pad.l * g.ratio, g.h - 8 * g.ratio);
      ctx.save();
      ctx.translate(12 * g.ratio, g.py((y0 + y1) / 2));
      ctx.rotate(-Math.PI / 2);
      ctx.textAlign = 'center';
      ctx.fillText(series.y_label, 0, 0);
      ctx.restore();
      for (const e of state.events) {
        // Loop closures: full height, two pixels wide on whole pixels (crisp, in their colour).
        const closure = e.kind === 'loop_closure';
        const x = closure ? Math.round(g.px(e.t)) : g.px(e.t);
        ctx.strokeStyle = closure ? closureColor(e) : 'rgba(0, 0, 0, 0.18)';
        ctx.lineWidth = (closure ? 2 : 1) * g.ratio;
        ctx.beginPath();
        ctx.moveTo(x, g.py(y0));
        ctx.lineTo(x, g.py(closure ? y1 : y0 + 0.15 * (y1 - y0)));
        ctx.stroke();
      }
      ctx.lineWidth = g.ratio;
      lines.forEach((line, index) => {
        ctx.strokeStyle = line.color;
        ctx.fillStyle = line.color;
        ctx.lineWidth = 1.4 * g.ratio;
        if (series.bars) {
          const width = (g.px(1) - g.px(0)) * 0.8 / lines.length;
          line.y.forEach((v, i) => { if (v !== null) ctx.fillRect(g.px(i) - 0.4 * (g.px(1) - g.px(0)) + index * width, g.py(v), width, g.py(y0) - g.py(v)); });
          return;
        }
        ctx.beginPath();
        let started = false;
        for (let i = 0; i < line.x.length; i += 1) {
          if (line.y[i] === null) { started = false; continue; }
          if (!started) ctx.moveTo(g.px(line.x[i]), g.py(line.y[i]));
          else ctx.lineTo(g.px(line.x[i]), g.py(line.y[i]));
          started = true;
        }
        ctx.stroke();
      });
      let lx = g.w - pad.r * g.ratio;
      for (const line of lines.slice().reverse()) {
        const w = ctx.measureText(line.name).width;
        lx -= w + 16 * g.ratio;
        ctx.fillStyle = line.color;
        ctx.fillRect(lx, 5 * g.ratio, 10 * g.ratio, 8 * g.ratio);
        ctx.fillStyle = '#222';
        ctx.fillText(line.name, lx + 13 * g.ratio, 13 * g.ratio);
      }
      if (state.cursor !== null) {
        ctx.strokeStyle = '#000';
        ctx.beginPath();
        ctx.moveTo(g.px(state.cursor), g.py(y0));
        ctx.lineTo(g.px(state.cursor), g.py(y1));
        ctx.stroke();
      }
    };
    const xAt = (e) => { const g = geometry(); const r = canvas.getBoundingClientRect(); const sx = (e.clientX - r.left) * g.ratio; return x0 + (sx - pad.l * g.ratio) / (g.w - (pad.l + pad.r) * g.ratio) * (x1 - x0); };
    canvas.addEventListener('mousemove', (e) => {
      const x = xAt(e);
      const readout = [];
      for (const line of lines) {
        if (series.bars) {
          const i = Math.round(x);
          if (i >= 0 && i < line.y.length) readout.push((series.categories[i] || i) + ' ' + line.name + ': ' + formatNumber(line.y[i]));
          continue;
        }
        let best = -1;
        for (let i = 0; i < line.x.length; i += 1) if (best < 0 || Math.abs(line.x[i] - x) < Math.abs(line.x[best] - x)) best = i;
        if (best >= 0) readout.push(line.name + ' at ' + formatNumber(line.x[best] - shift) + ': ' + formatNumber(line.y[best]));
      }
      tip.textContent = readout.join('\n');
      tip.style.left = Math.min(e.offsetX + 10, canvas.clientWidth - 200) + 'px';
      tip.style.top = '20px';
      tip.style.display = readout.length ? 'block' : 'none';
      if (series.timeline && state.onTime) { state.cursor = x; state.onTime(x); draw(); }
    });
    canvas.addEventListener('mouseleave', () => { tip.style.display = 'none'; });
    new ResizeObserver(draw).observe(canvas);
    return { element: box, draw, setCursor(t) { state.cursor = t; draw(); } };
  }

  function metricsTable(runs) {
    const keys = [];
    const units = {};
    for (const run of runs) for (const row of run.metrics) { if (!(row.key in units)) keys.push(row.key); units[row.key] = row.unit; }
    keys.sort();
    const table = el('table', { class: 'metrics' });
    const head = el('tr', {}, el('th', { text: 'metric' }), el('th', { text: 'unit' }));
    for (const run of runs) head.append(el('th', { text: runs.length > 1 ? run.title : 'value' }));
    table.append(head);
    for (const key of keys) {
      const row = el('tr', {}, el('td', { text: key }), el('td', { text: units[key] || '–' }));
      for (const run of runs) {
        const found = run.metrics.find((m) => m.key === key);
        row.append(el('td', { class: 'num', text: found ? formatNumber(found.value) : '' }));
      }
      table.append(row);
    }
    return table;
  }

  // ---------------------------------------------------------------- a group of runs in one view
  function layerToggle(container, view, item, label, color) {
    const box = el('input', { type: 'checkbox' });
    box.checked = item.visible;
    box.addEventListener('change', () => { item.visible = box.checked; view.draw(); });
    const swatch = el('span', { class: 'swatch' });
    swatch.style.background = color || '#888';
    container.append(el('label', { 'data-layer': label }, box, swatch, label));
  }

  async function buildGroup(parent, runs) {
    const section = el('section', { class: 'group' });
    parent.append(section);
    section.append(el('h2', { text: runs.map((r) => r.title).join('  ·  ') }));
    const toggles = el('div', { class: 'layers' });
    section.append(toggles);
    const view = new MapView(section);
    const panel = { view, runs, element: section, timeCursor: null };
    const multi = runs.length > 1;
    let cursorTrajectory = null;
    for (const [index, run] of runs.entries()) {
      const prefix = multi ? run.title + ': ' : '';
      if (run.map) {
        const loaded = await loadMap(run.map);
        const map = {
          name: prefix + 'map', visible: index === 0, meta: loaded.meta, levels: loaded.levels,
          draw(ctx, v) { drawStaticMap(ctx, v, loaded); },
          cellAt(wx, wy) { return staticCellAt(loaded, wx, wy); },
          bounds() { const m = loaded.meta; return [m.origin_m[0], m.origin_m[1], m.origin_m[0] + m.width * m.resolution_m, m.origin_m[1] + m.height * m.resolution_m]; },
        };
        view.maps.push(map);
        layerToggle(toggles, view, map, map.name, '#ccc');
      }
      for (const trajectory of run.trajectories) {
        const color = multi && trajectory.role === 'estimate' ? RUN_COLORS[index % RUN_COLORS.length] : ROLE_COLORS[trajectory.role] || ROLE_COLORS.other;
        const layer = trajectoryLayer({ ...trajectory, label: prefix + trajectory.name }, color);
        view.layers.push(layer);
        layerToggle(toggles, view, layer, layer.name, color);
        if (!cursorTrajectory && trajectory.role === 'estimate') cursorTrajectory = trajectory;
      }
      for (const shapes of run.shapes) {
        const layer = shapesLayer({ ...shapes, label: prefix + shapes.name });
        view.layers.push(layer);
        layerToggle(toggles, view, layer, layer.name, shapes.color);
      }
      for (const set of run.point_sets) {
        const layer = pointLayer({ ...set, label: prefix + set.name });
        view.layers.push(layer);
        layerToggle(toggles, view, layer, layer.name, set.color);
      }
      for (const accepted of [true, false]) {
        const closures = loopClosureLayer(run.events, accepted);
        if (!closures) continue;
        closures.name = prefix + closures.name;
        view.layers.push(closures);
        layerToggle(toggles, view, closures, closures.name, closures.color);
      }
    }
    if (cursorTrajectory) {
      const cursor = { name: 'time cursor', visible: true, t: null, draw(ctx, v) { if (this.t === null) return 0; poseMarker(ctx, v, poseAt(cursorTrajectory, this.t), '#000'); return 1; } };
      view.layers.push(cursor);
      panel.setTime = (t) => { cursor.t = t; view.requestDraw(); };
    }
    const charts = el('div', { class: 'charts' });
    section.append(charts);
    for (const run of runs) {
      for (const series of run.series) {
        const title = (multi ? run.title + ': ' : '') + series.title;
        const c = chart({ ...series, title }, series.timeline ? { events: run.events, onTime: panel.setTime } : {});
        charts.append(c.element);
        c.draw();
      }
    }
    for (const run of runs) {
      for (const image of run.images || []) {
        const figure = el('figure', { class: 'figure' }, el('img', { src: 'data:image/png;base64,' + image.png, alt: image.caption }), el('figcaption', { text: image.caption }));
        section.append(figure);
      }
    }
    const details = el('details', { open: '' }, el('summary', { text: 'metrics' }), metricsTable(runs));
    section.append(details);
    for (const run of runs) {
      if (run.notes) section.append(el('details', {}, el('summary', { text: (multi ? run.title + ': ' : '') + 'report' }), el('pre', { class: 'notes', text: run.notes })));
    }
    if (!view.maps.length && !view.layers.length) {
      view.root.style.display = 'none';
      toggles.style.display = 'none';
    }
    view.fit();
    view.draw();
    api.panels.push(panel);
    return panel;
  }

  // ---------------------------------------------------------------- live view (--serve)
  function startLive(parent, url) {
    const section = el('section', { class: 'group' });
    parent.append(section);
    section.append(el('h2', { text: 'live' }));
    const toggles = el('div', { class: 'layers' });
    section.append(toggles);
    const view = new MapView(section);
    view.status.style.display = 'block';
    view.status.textContent = 'connecting…';
    const live = (api.live = { frames: 0, poseTimes: [], done: false, lastPose: null, maxPlanPoints: 0, maxLandmarks: 0, loopClosures: 0, trajectoryResets: 0, view, tiles: new Map(), resolution: 0.05, meta: null });
    const trajectory = { name: 'estimate', t: [], x: [], y: [], theta: [] };
    live.trajectory = trajectory;
    let path = new Path2D();
    const map = {
      name: 'map', visible: true, meta: { occupied_probability: 0.65, free_probability: 0.45 },
      draw(ctx, v) {
        const size = 64 * live.resolution * v.scale;
        for (const tile of live.tiles.values()) {
          const x = v.toScreenX(tile.x * 64 * live.resolution);
          const y = v.toScreenY((tile.y * 64 + 64) * live.resolution);
          if (x > v.width || y > v.height || x + size < 0 || y + size < 0) continue;
          ctx.drawImage(tile.bitmap, x, y, size, size);
        }
      },
      cellAt(wx, wy) {
        const cx = Math.floor(wx / live.resolution);
        const cy = Math.floor(wy / live.resolution);
        const tile = live.tiles.get((cx >> 6) + ',' + (cy >> 6));
        if (!tile) return null;
        return cellByte(pixelOf(tile.bitmap, cx & 63, 63 - (cy & 63)));
      },
      bounds() { return null; },
    };
    view.maps.push(map);
    layerToggle(toggles, view, map, 'map', '#ccc');
    const estimate = {
      name: 'estimate', visible: true,
      bounds() { return trajectory.x.length ? [Math.min(...trajectory.x), Math.min(...trajectory.y), Math.max(...trajectory.x), Math.max(...trajectory.y)] : null; },
      draw(ctx, v) { v.worldTransform(ctx); ctx.strokeStyle = ROLE_COLORS.estimate; ctx.lineWidth = 1.6 * v.ratio / v.scale; ctx.stroke(path); return trajectory.x.length; },
    };
    const particles = { name: 'particles', visible: true, points: [], draw(ctx, v) { ctx.fillStyle = 'rgba(224, 123, 0, 0.8)'; for (const p of this.points) ctx.fillRect(v.toScreenX(p[0]) - 1.5 * v.ratio, v.toScreenY(p[1]) - 1.5 * v.ratio, 3 * v.ratio, 3 * v.ratio); return this.points.length; } };
    const planned = { name: 'planned path', visible: true, points: [], draw(ctx, v) { if (!this.points.length) return 0; ctx.strokeStyle = '#008b8b'; ctx.lineWidth = 2 * v.ratio; ctx.setLineDash([6 * v.ratio, 4 * v.ratio]); ctx.beginPath(); this.points.forEach((p, i) => (i ? ctx.lineTo(v.toScreenX(p[0]), v.toScreenY(p[1])) : ctx.moveTo(v.toScreenX(p[0]), v.toScreenY(p[1])))); ctx.stroke(); return this.points.length; } };
    const landmarks = { name: 'landmarks', visible: true, points: [], draw(ctx, v) { ctx.strokeStyle = '#8a3ab9'; ctx.lineWidth = 1.5 * v.ratio; for (const p of this.points) { ctx.beginPath(); ctx.arc(v.toScreenX(p[0]), v.toScreenY(p[1]), 4 * v.ratio, 0, 2 * Math.PI); ctx.stroke(); } return this.points.length; } };
    const pose = { name: 'pose', visible: true, value: null, draw(ctx, v) { poseMarker(ctx, v, this.value, '#d01e1e', 10); return this.value ? 1 : 0; } };
    // The graph method's loop closures so far, drawn as report.html draws them (each frame that
    // carries them carries them all).
    const closureLayers = [true, false].map((accepted) => ({
      name: accepted ? 'loop closures' : 'loop closures (down-weighted)', visible: true, accepted, layer: null,
      draw(ctx, v) { return this.layer ? this.layer.draw(ctx, v) : 0; },
      nearest(sx, sy, v) { return this.layer ? this.layer.nearest(sx, sy, v) : null; },
    }));
    for (const [layer, color] of [[estimate, ROLE_COLORS.estimate], [particles, '#e07b00'], [planned, '#008b8b'], [landmarks, '#8a3ab9'], [closureLayers[0], CLOSURE_COLORS.accepted], [closureLayers[1], CLOSURE_COLORS.down], [pose, '#d01e1e']]) {
      view.layers.push(layer);
      layerToggle(toggles, view, layer, layer.name, color);
    }
    let fitted = false;
    let queue = Promise.resolve();
    const apply = async (frame) => {
      // What the page showed while the job ran, kept for the tests when the result arrives.
      if (frame.final) live.beforeFinal = { tiles: new Map(live.tiles), trajectory: { t: trajectory.t.slice(), x: trajectory.x.slice(), y: trajectory.y.slice() }, pose: live.lastPose, loopClosures: live.loopClosures, trajectoryResets: live.trajectoryResets };
      if (frame.map) {
        live.resolution = frame.map.resolution_m;
        map.meta.occupied_probability = frame.map.occupied_probability;
        map.meta.free_probability = frame.map.free_probability;
        const decoded = await Promise.all(frame.map.tiles.map(async (t) => ({ x: t.x, y: t.y, bitmap: await decodePng(t.png) })));
        for (const tile of decoded) live.tiles.set(tile.x + ',' + tile.y, tile);
      }
      if (frame.poses_reset) { live.trajectoryResets += 1; path = new Path2D(); trajectory.t = []; trajectory.x = []; trajectory.y = []; trajectory.theta = []; }
      for (const p of frame.poses || []) {
        if (!trajectory.x.length) path.moveTo(p[1], p[2]);
        else path.lineTo(p[1], p[2]);
        trajectory.t.push(p[0]); trajectory.x.push(p[1]); trajectory.y.push(p[2]); trajectory.theta.push(p[3]);
      }
      if (frame.pose) { pose.value = frame.pose; live.lastPose = frame.pose; live.poseTimes.push(performance.now()); }
      if (frame.particles) particles.points = frame.particles;
      if (frame.path) { planned.points = frame.path; live.maxPlanPoints = Math.max(live.maxPlanPoints, frame.path.length); }
      if (frame.loop_closures) {
        for (const layer of closureLayers) layer.layer = loopClosureLayer(frame.loop_closures, layer.accepted);
        live.loopClosures = frame.loop_closures.length;
      }
      if (frame.landmarks) { landmarks.points = frame.landmarks; live.maxLandmarks = Math.max(live.maxLandmarks, frame.landmarks.length); }
      live.frames += 1;
      view.status.textContent = (frame.final ? 'finished' : 'running') + ' · t ' + (frame.t || 0).toFixed(1) + ' s · ' + live.frames + ' updates';
      if (!fitted && trajectory.x.length) { fitted = true; view.scale = 30; view.cx = trajectory.x[0]; view.cy = trajectory.y[0]; }
      if (frame.final) { live.done = true; view.fit(); }
      view.requestDraw();
    };
    const source = new EventSource(url);
    source.onmessage = (message) => {
      const frame = JSON.parse(message.data);
      queue = queue.then(() => apply(frame));
      if (frame.final) source.close();
    };
    source.onerror = () => { if (!live.done) view.status.textContent = 'disconnected'; source.close(); };
    // Occupancy classes ('0' unknown, '1' free, '2' occupied, '3' in between) of cells [x0, x0 + w) × [y0, y0 + h),
    // row 0 = the top row (y0 + h - 1), as map.pgm holds them; of the map shown last, or (beforeFinal) of
    // the one shown just before the job's result: for the tests.
    live.exportCells = async (x0, y0, w, h, beforeFinal) => {
      await queue;
      const canvas = document.createElement('canvas');
      canvas.width = canvas.height = 64;
      const ctx = canvas.getContext('2d', { willReadFrequently: true });
      const out = new Uint8Array(w * h);
      for (const tile of (beforeFinal ? live.beforeFinal.tiles : live.tiles).values()) {
        const [tx, ty] = [tile.x * 64, tile.y * 64];
        if (tx >= x0 + w || ty >= y0 + h || tx + 64 <= x0 || ty + 64 <= y0) continue;
        ctx.clearRect(0, 0, 64, 64);
        ctx.drawImage(tile.bitmap, 0, 0);
        const data = ctx.getImageData(0, 0, 64, 64).data;
        for (let j = Math.max(0, y0 - ty); j < Math.min(64, y0 + h - ty); j += 1) {
          for (let i = Math.max(0, x0 - tx); i < Math.min(64, x0 + w - tx); i += 1) {
            const k = 4 * ((63 - j) * 64 + i);
            const byte = cellByte([data[k], data[k + 1], data[k + 2]]);
            if (byte === UNKNOWN) continue;
            const p = byte / 254;
            out[(y0 + h - 1 - ty - j) * w + tx + i - x0] = p > map.meta.occupied_probability ? 2 : p < map.meta.free_probability ? 1 : 3;
          }
        }
      }
      // As a string of digits: a few MB of JSON numbers would cost the test more than the page.
      return new TextDecoder().decode(out.map((c) => c + 48));
    };
  }

  // ---------------------------------------------------------------- page
  async function main() {
    const data = JSON.parse(document.getElementById('laserslam-data').textContent);
    document.body.prepend(el('header', {}, el('h1', { text: data.title }), el('div', { class: 'sub', text: data.live ? 'live view' : data.runs.length + ' run' + (data.runs.length === 1 ? '' : 's') + ' · drag to pan, wheel to zoom, double-click to fit' })));
    const groups = el('main', { class: 'groups' });
    document.getElementById('app').append(groups);
    if (data.live) { startLive(groups, data.live); return; }
    const byFrame = [];
    for (const run of data.runs) {
      const shared = run.frame && byFrame.find((g) => g.frame === run.frame);
      if (shared) shared.runs.push(run);
      else byFrame.push({ frame: run.frame, runs: [run] });
    }
    if (byFrame.length > 1) groups.classList.add('side-by-side');
    for (const group of byFrame) await buildGroup(groups, group.runs);
  }

  api.ready = main().catch((error) => { api.errors.push(String(error && error.stack || error)); console.error(error); });
})();
