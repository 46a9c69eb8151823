(function () {
  'use strict';
  var body = document.body;
  var errors = 0;
  body.setAttribute('data-js-errors', '0');
  window.addEventListener('error', function (e) {
    errors += 1;
    body.setAttribute('data-js-errors', String(errors));
    var b = document.getElementById('js-error-banner');
    if (b) { b.hidden = false; b.textContent = 'Report script error: ' + (e.message || e); }
  });

  var SVGNS = 'http://www.w3.org/2000/svg';
  var DATA = JSON.parse(document.getElementById('msh-data').textContent);
  var STATE_COLORS = { Idle: '#9ca3af', Init: '#a78bfa', PreChecks: '#60a5fa', Takeoff: '#34d399',
    Mission: '#3b82f6', Land: '#14b8a6', EmergencyLand: '#f97316', Terminate: '#6b7280' };
  var EXTRA = ['#e11d48', '#84cc16', '#0ea5e9', '#d946ef', '#eab308', '#64748b', '#10b981'];

  function h(tag, attrs, text) {
    var e = document.createElement(tag);
    if (attrs) { for (var k in attrs) { e.setAttribute(k, attrs[k]); } }
    if (text !== undefined && text !== null) { e.textContent = String(text); }
    return e;
  }
  function s(tag, attrs, text) {
    var e = document.createElementNS(SVGNS, tag);
    if (attrs) { for (var k in attrs) { e.setAttribute(k, attrs[k]); } }
    if (text !== undefined && text !== null) { e.textContent = String(text); }
    return e;
  }
  function stateColor(name) {
    if (STATE_COLORS[name]) { return STATE_COLORS[name]; }
    var hsh = 0;
    for (var i = 0; i < name.length; i++) { hsh = (hsh * 31 + name.charCodeAt(i)) >>> 0; }
    return EXTRA[hsh % EXTRA.length];
  }
  function niceStep(span, ticks) {
    if (!(span > 0)) { return 1; }
    var raw = span / ticks, mag = Math.pow(10, Math.floor(Math.log10(raw))), f = raw / mag;
    return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * mag;
  }
  function fmt(v, d) { return (v === null || v === undefined) ? '' : Number(v).toFixed(d); }
  function tickLabel(v) { return String(Math.round(v * 1e6) / 1e6); }
  function outcomeBadge(o) {
    var info = DATA.outcomes[o] || [o, '#6b7280'];
    return h('span', { 'class': 'badge outcome-' + o }, info[0]);
  }

  // ------------------------------------------------------------------ sortable tables
  function sortTable(table, col, th) {
    var tbody = table.tBodies[0];
    var rows = Array.prototype.slice.call(tbody.rows);
    var asc = th.getAttribute('aria-sort') !== 'ascending';
    var key = function (r) {
      var c = r.cells[col];
      var v = c.hasAttribute('data-v') ? c.getAttribute('data-v') : c.textContent;
      return v.trim();
    };
    rows.sort(function (a, b) {
      var ka = key(a), kb = key(b);
      var ea = ka === '', eb = kb === '';
      if (ea || eb) { return ea && eb ? a.dataset.i - b.dataset.i : (ea ? 1 : -1); }
      var na = Number(ka), nb = Number(kb), r;
      if (isFinite(na) && isFinite(nb)) { r = na - nb; }
      else if (isFinite(na) !== isFinite(nb)) { r = isFinite(na) ? -1 : 1; }
      else { r = ka < kb ? -1 : ka > kb ? 1 : 0; }
      if (!asc) { r = -r; }
      return r !== 0 ? r : a.dataset.i - b.dataset.i;
    });
    var ths = table.tHead.rows[0].cells;
    for (var i = 0; i < ths.length; i++) { ths[i].removeAttribute('aria-sort'); }
    th.setAttribute('aria-sort', asc ? 'ascending' : 'descending');
    rows.forEach(function (r) { tbody.appendChild(r); });
  }
  Array.prototype.forEach.call(document.querySelectorAll('table.sortable'), function (table) {
    Array.prototype.forEach.call(table.tHead.rows[0].cells, function (th, col) {
      th.tabIndex = 0;
      th.addEventListener('click', function () { sortTable(table, col, th); });
      th.addEventListener('keydown', function (e) {
        if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); sortTable(table, col, th); }
      });
    });
  });

  var trialsTable = document.getElementById('trials-table');
  var filter = document.getElementById('trial-filter');
  if (filter && trialsTable) {
    filter.addEventListener('input', function () {
      var q = filter.value.toLowerCase();
      Array.prototype.forEach.call(trialsTable.tBodies[0].rows, function (r) {
        r.hidden = q !== '' && r.textContent.toLowerCase().indexOf(q) < 0;
      });
    });
  }
  if (trialsTable) {
    trialsTable.tBodies[0].addEventListener('click', function (e) {
      if (e.target.closest('a')) { return; }
      var tr = e.target.closest('tr');
      if (tr && tr.dataset.trial !== undefined) { location.hash = 'trial-' + tr.dataset.trial; }
    });
  }

  // ------------------------------------------------------------------ charts (per trial)
  function lineChart(opt) {
    var W = 620, H = opt.height || 200, ml = 52, mr = 14, mt = 26, mb = 34;
    var svg = s('svg', { 'class': 'chart line-chart', id: opt.id, viewBox: '0 0 ' + W + ' ' + H,
      width: W, height: H });
    svg.appendChild(s('text', { 'class': 'chart-title', x: W / 2, y: 16 }, opt.title));
    var t = opt.t, t0 = t[0], t1 = opt.tend > t0 ? opt.tend : t0 + 1;
    var lo = Infinity, hi = -Infinity;
    opt.series.forEach(function (se) {
      se.v.forEach(function (v) { if (v !== null) { lo = Math.min(lo, v); hi = Math.max(hi, v); } });
    });
    if (opt.ymin !== undefined) { lo = Math.min(lo, opt.ymin); }
    if (opt.ymax !== undefined) { hi = Math.max(hi, opt.ymax); }
    if (!isFinite(lo)) { lo = 0; hi = 1; }
    if (hi - lo < 1e-9) { hi = lo + 1; }
    var ystep = niceStep(hi - lo, 4);
    lo = Math.floor(lo / ystep) * ystep; hi = Math.ceil(hi / ystep) * ystep;
    var X = function (v) { return ml + (W - ml - mr) * (v - t0) / (t1 - t0); };
    var Y = function (v) { return H - mb - (H - mb - mt) * (v - lo) / (hi - lo); };
    for (var yv = lo; yv <= hi + ystep * 1e-6; yv += ystep) {
      svg.appendChild(s('line', { 'class': 'grid', x1: ml, x2: W - mr, y1: Y(yv), y2: Y(yv) }));
      svg.appendChild(s('text', { 'class': 'tick y-tick', x: ml - 5, y: Y(yv) + 4 },
        opt.percent ? Math.round(yv * 100) + '%' : tickLabel(yv)));
    }
    var xstep = niceStep(t1 - t0, 6);
    for (var xv = Math.ceil(t0 / xstep) * xstep; xv <= t1 + 1e-9; xv += xstep) {
      svg.appendChild(s('line', { 'class': 'axis', x1: X(xv), x2: X(xv), y1: H - mb, y2: H - mb + 4 }));
      svg.appendChild(s('text', { 'class': 'tick x-tick', x: X(xv), y: H - mb + 15 }, tickLabel(xv)));
    }
    svg.appendChild(s('line', { 'class': 'axis', x1: ml, x2: W - mr, y1: H - mb, y2: H - mb }));
    svg.appendChild(s('line', { 'class': 'axis', x1: ml, x2: ml, y1: mt, y2: H - mb }));
    svg.appendChild(s('text', { 'class': 'axis-title', x: (ml + W - mr) / 2, y: H - 4 }, 'time [s]'));
    svg.appendChild(s('text', { 'class': 'axis-title', transform: 'translate(12,' + (mt + H - mb) / 2 +
      ') rotate(-90)' }, opt.ylabel));
    (opt.markers || []).forEach(function (m) {
      if (m.t === null || m.t === undefined) { return; }
      var x = X(m.t);
      svg.appendChild(s('line', { x1: x, x2: x, y1: mt, y2: H - mb, stroke: m.color,
        'stroke-dasharray': '4 3', 'stroke-width': 1.5 }));
      svg.appendChild(s('text', { x: x + 3, y: mt + 10, fill: m.color, 'font-size': 11 }, m.label));
    });
    var lx = W - mr - 8;
    opt.series.forEach(function (se, k) {
      var pts = [], polys = [];
      se.v.forEach(function (v, i) {
        if (v === null || t[i] === null) { if (pts.length) { polys.push(pts); pts = []; } return; }
        pts.push(X(t[i]).toFixed(1) + ',' + Y(v).toFixed(1));
      });
      if (pts.length) { polys.push(pts); }
      polys.forEach(function (p) {
        svg.appendChild(s('polyline', { 'class': 'series ' + (se.cls || ''), points: p.join(' '),
          fill: 'none', stroke: se.color, 'stroke-width': 2, 'stroke-dasharray': se.dash || '' }));
      });
      var ty = mt + 12 + 14 * k;
      svg.appendChild(s('line', { x1: lx - 90, x2: lx - 74, y1: ty - 4, y2: ty - 4, stroke: se.color,
        'stroke-width': 2, 'stroke-dasharray': se.dash || '' }));
      svg.appendChild(s('text', { 'class': 'legend', x: lx - 70, y: ty }, se.name));
    });
    return svg;
  }

  function stateTimeline(tr) {
    var W = 620, H = 64, ml = 52, mr = 14;
    var svg = s('svg', { 'class': 'chart state-timeline', id: 'trial-states',
      viewBox: '0 0 ' + W + ' ' + H, width: W, height: H });
    var t0 = tr.s.t[0], t1 = tr.tend > t0 ? tr.tend : t0 + 1;
    var X = function (v) { return ml + (W - ml - mr) * (v - t0) / (t1 - t0); };
    svg.appendChild(s('text', { 'class': 'tick y-tick', x: ml - 5, y: 28 }, 'FSM'));
    tr.seg.forEach(function (sg, i) {
      var a = sg[0], b = i + 1 < tr.seg.length ? tr.seg[i + 1][0] : t1;
      var x = X(a), w = Math.max(1, X(b) - X(a));
      var r = s('rect', { 'class': 'state-band', 'data-state': sg[1], x: x, y: 12, width: w,
        height: 24, fill: stateColor(sg[1]) });
      r.appendChild(s('title', null, sg[1] + ': ' + fmt(a, 1) + ' – ' + fmt(b, 1) + ' s'));
      svg.appendChild(r);
      if (w > sg[1].length * 6.5 + 6) {
        svg.appendChild(s('text', { x: x + w / 2, y: 28, 'text-anchor': 'middle', fill: '#fff',
          'font-size': 11, 'font-weight': 600 }, sg[1]));
      }
    });
    var xstep = niceStep(t1 - t0, 6);
    for (var xv = Math.ceil(t0 / xstep) * xstep; xv <= t1 + 1e-9; xv += xstep) {
      svg.appendChild(s('text', { 'class': 'tick x-tick', x: X(xv), y: 52 }, tickLabel(xv)));
    }
    return svg;
  }

  function trajectory(tr) {
    var S = tr.s, W = 540;
    var xs = [], ys = [];
    [['x', 'y'], ['ex', 'ey']].forEach(function (p) {
      S[p[0]].forEach(function (v, i) { if (v !== null && S[p[1]][i] !== null) { xs.push(v); ys.push(S[p[1]][i]); } });
    });
    if (tr.lx !== null && tr.ly !== null) { xs.push(tr.lx); ys.push(tr.ly); }
    if (!xs.length) { return h('p', { 'class': 'empty' }, 'No position samples.'); }
    var x0 = Math.min.apply(null, xs), x1 = Math.max.apply(null, xs);
    var y0 = Math.min.apply(null, ys), y1 = Math.max.apply(null, ys);
    var span = Math.max(x1 - x0, y1 - y0, 40);
    var cx = (x0 + x1) / 2, cy = (y0 + y1) / 2, half = span * 0.6;
    x0 = cx - half; x1 = cx + half; y0 = cy - half; y1 = cy + half;
    var sc = W / (x1 - x0), Hh = W;
    var P = function (x, y) { return [((x - x0) * sc).toFixed(1), ((y1 - y) * sc).toFixed(1)]; };
    var svg = s('svg', { 'class': 'chart trajectory', id: 'trial-traj', viewBox: '0 0 ' + W + ' ' + Hh,
      width: W, height: Hh });
    svg.appendChild(s('rect', { x: 0, y: 0, width: W, height: Hh, fill: '#e5e7eb' }));
    var img = document.getElementById('map-terrain');
    if (img && DATA.terrain) {
      var T = DATA.terrain, a = P(T[0], T[3]);
      svg.appendChild(s('image', { 'class': 'terrain', x: a[0], y: a[1], width: ((T[2] - T[0]) * sc).toFixed(1),
        height: ((T[3] - T[1]) * sc).toFixed(1), preserveAspectRatio: 'none', href: img.getAttribute('href') }));
    }
    function path(kx, ky, attrs) {
      var pts = [];
      S[kx].forEach(function (v, i) {
        if (v !== null && S[ky][i] !== null) { pts.push(P(v, S[ky][i]).join(',')); }
      });
      if (pts.length) {
        attrs.points = pts.join(' ');
        attrs.fill = 'none';
        svg.appendChild(s('polyline', attrs));
      }
    }
    path('x', 'y', { 'class': 'path-true', stroke: '#111827', 'stroke-width': 4, opacity: 0.35 });
    path('x', 'y', { 'class': 'path-true', stroke: '#fde047', 'stroke-width': 2.5 });
    path('ex', 'ey', { 'class': 'path-est', stroke: '#06b6d4', 'stroke-width': 2, 'stroke-dasharray': '6 4' });
    for (var i = 0; i < S.x.length; i++) {
      if (S.x[i] !== null && S.y[i] !== null) {
        var st = P(S.x[i], S.y[i]);
        svg.appendChild(s('rect', { 'class': 'start', x: st[0] - 5, y: st[1] - 5, width: 10, height: 10,
          fill: '#fff', stroke: '#111827', 'stroke-width': 1.5 }));
        break;
      }
    }
    if (tr.lx !== null && tr.ly !== null) {
      var lp = P(tr.lx, tr.ly), info = DATA.outcomes[tr.outcome] || ['', '#6b7280'];
      var c = s('circle', { 'class': 'landing-marker', cx: lp[0], cy: lp[1], r: 7, fill: info[1],
        stroke: '#fff', 'stroke-width': 2 });
      c.appendChild(s('title', null, 'landing (' + fmt(tr.lx, 1) + ', ' + fmt(tr.ly, 1) + ')'));
      svg.appendChild(c);
    }
    var len = niceStep(span / 4, 1), px = len * sc;
    svg.appendChild(s('rect', { x: 8, y: Hh - 32, width: px + 20, height: 24, rx: 4, fill: 'rgba(255,255,255,.85)' }));
    svg.appendChild(s('line', { x1: 18, x2: 18 + px, y1: Hh - 14, y2: Hh - 14, stroke: '#111', 'stroke-width': 3 }));
    svg.appendChild(s('text', { x: 18 + px / 2, y: Hh - 18, 'text-anchor': 'middle', 'font-size': 11 }, len + ' m'));
    svg.appendChild(s('text', { x: W - 16, y: 24, 'text-anchor': 'middle', 'font-size': 13,
      'font-weight': 700, fill: '#111', stroke: '#fff', 'stroke-width': 3, 'paint-order': 'stroke' }, 'N'));
    svg.appendChild(s('path', { d: 'M' + (W - 16) + ' 28 l-5 12 l5 -3 l5 3 z', fill: '#111' }));
    return svg;
  }

  function table(id, heads, rows) {
    var wrap = h('div', { 'class': 'table-wrap' });
    var t = h('table', { 'class': 'data', id: id });
    var tr = h('tr');
    heads.forEach(function (x) { tr.appendChild(h('th', null, x)); });
    t.appendChild(h('thead')).appendChild(tr);
    var tb = h('tbody');
    rows.forEach(function (r) {
      var row = h('tr');
      r.forEach(function (c) {
        if (c instanceof Node) { row.appendChild(h('td')).appendChild(c); } else { row.appendChild(h('td', null, c)); }
      });
      tb.appendChild(row);
    });
    t.appendChild(tb);
    wrap.appendChild(t);
    return wrap;
  }

  function renderTrial(k) {
    var box = document.getElementById('trial-view-body');
    var tr = DATA.trials[k];
    while (box.firstChild) { box.removeChild(box.firstChild); }
    Array.prototype.forEach.call(document.querySelectorAll('#trials-table tr.selected'),
      function (r) { r.classList.remove('selected'); });
    body.setAttribute('data-trial-view', String(k));
    if (!tr) { box.appendChild(h('p', { 'class': 'warn' }, 'There is no trial ' + k + ' in this campaign.')); return; }
    var row = document.getElementById('row-' + k);
    if (row) { row.classList.add('selected'); }
    var head = h('div', { 'class': 'trial-head' });
    head.appendChild(h('h3', null, 'Trial ' + k));
    head.appendChild(outcomeBadge(tr.outcome));
    var pos = DATA.order.indexOf(Number(k));
    if (pos > 0) { head.appendChild(h('a', { href: '#trial-' + DATA.order[pos - 1] }, '◀ previous')); }
    if (pos >= 0 && pos + 1 < DATA.order.length) { head.appendChild(h('a', { href: '#trial-' + DATA.order[pos + 1] }, 'next ▶')); }
    box.appendChild(head);
    var grid = h('div', { 'class': 'trial-grid' });
    var left = h('div'), right = h('div', { 'class': 'trial-charts' });
    if (tr.s) {
      left.appendChild(trajectory(tr));
      var leg = h('p', { 'class': 'legend-inline' });
      leg.appendChild(h('span', null, '━ true path (yellow)'));
      leg.appendChild(h('span', null, '┅ estimated path (cyan)'));
      leg.appendChild(h('span', null, '□ start  ● landing'));
      left.appendChild(leg);
      var markers = [{ t: tr.ti, label: 'event', color: '#dc2626' }, { t: tr.tf, label: 'fault', color: '#7c3aed' }];
      right.appendChild(lineChart({ id: 'trial-alt', title: 'Height above ground', ylabel: 'AGL [m]', t: tr.s.t,
        tend: tr.tend, ymin: 0, markers: markers, series: [{ name: 'AGL', v: tr.s.agl, color: '#2563eb' }] }));
      right.appendChild(lineChart({ id: 'trial-soc', title: 'Battery state of charge', ylabel: 'SoC', t: tr.s.t,
        tend: tr.tend, percent: true, ymin: 0, ymax: 1, markers: markers,
        series: [{ name: 'SoC', v: tr.s.soc, color: '#16a34a' }] }));
      right.appendChild(stateTimeline(tr));
      var sl = h('p', { 'class': 'legend-inline' });
      var seen = {};
      tr.seg.forEach(function (sg) {
        if (seen[sg[1]]) { return; }
        seen[sg[1]] = true;
        var sp = h('span');
        sp.appendChild(h('span', { 'class': 'swatch', style: 'background:' + stateColor(sg[1]) }));
        sp.appendChild(document.createTextNode(sg[1]));
        sl.appendChild(sp);
      });
      right.appendChild(sl);
    } else {
      left.appendChild(h('p', { 'class': 'empty' }, 'No time series for this trial (series/' + k + '.csv).'));
    }
    grid.appendChild(left);
    grid.appendChild(right);
    box.appendChild(grid);
    var lists = h('div', { 'class': 'trial-lists' });
    var kv = h('table', { 'class': 'kv', id: 'trial-kv' });
    tr.kv.forEach(function (p) {
      var r = h('tr');
      r.appendChild(h('th', null, p[0]));
      r.appendChild(h('td', null, p[1]));
      kv.appendChild(r);
    });
    var kvBox = h('div');
    kvBox.appendChild(h('h3', null, 'Parameters and results'));
    kvBox.appendChild(kv);
    lists.appendChild(kvBox);
    var evBox = h('div');
    evBox.appendChild(h('h3', null, 'Events (' + tr.ev.length + ')'));
    evBox.appendChild(table('trial-events', ['t [s]', 'source', 'event', 'state', 'detail'],
      tr.ev.map(function (e) { return [fmt(e[0], 2), e[1], e[2], e[3], e[4]]; })));
    evBox.appendChild(h('h3', null, 'Transitions (' + tr.tr.length + ')'));
    evBox.appendChild(table('trial-transitions', ['t [s]', 'from', 'to', 'event', 'correct'],
      tr.tr.map(function (e) { return [fmt(e[0], 2), e[1], e[2], e[3], e[4] ? '✓' : '✗ incorrect']; })));
    lists.appendChild(evBox);
    box.appendChild(lists);
  }

  function closeTrial() {
    body.removeAttribute('data-trial-view');
    if (/^#trial-/.test(location.hash)) {
      try { history.replaceState(null, '', location.pathname + location.search + '#trials'); }
      catch (e) { location.hash = 'trials'; }
    }
  }
  function fromHash() {
    var m = /^#trial-(-?\d+)$/.exec(location.hash);
    if (!m) { body.removeAttribute('data-trial-view'); return; }
    renderTrial(m[1]);
    document.getElementById('trial-view').scrollTop = 0;
  }
  window.addEventListener('hashchange', fromHash);
  document.getElementById('trial-close').addEventListener('click', closeTrial);
  document.getElementById('trial-backdrop').addEventListener('click', closeTrial);
  document.addEventListener('keydown', function (e) {
    if (e.key === 'Escape' && body.hasAttribute('data-trial-view')) { closeTrial(); }
  });
  fromHash();
  body.setAttribute('data-js', 'ready');
})();
