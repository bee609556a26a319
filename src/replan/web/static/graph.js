// Draws a behavior tree as a Groot2-like graph in SVG: one box per node with its ports,
// parents above children, changed ports highlighted. Input: the server's tree JSON
// ({tag, kind, name, path, ports: [[name, value, status]], children}).

const SVG = "http://www.w3.org/2000/svg";
const ROW = 16, TITLE = 22, PAD = 8, GAP_X = 24, GAP_Y = 40, CHAR = 6.7;
const COLORS = { Control: "#3b82f6", Action: "#16a34a", Condition: "#d97706", Decorator: "#7c3aed" };

function el(name, attrs, text) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

function measure(node) {
  const nameW = Math.max(...node.ports.map(([n]) => n.length), 4) * CHAR;
  const valW = Math.max(...node.ports.map(([, v]) => v.length), 0) * CHAR;
  const titleW = (node.tag.length + (node.name ? node.name.length + 3 : 0)) * (CHAR + 1);
  node._w = Math.max(titleW, nameW + valW + 3 * PAD, 90);
  node._nameW = nameW;
  node._h = TITLE + node.ports.length * ROW + (node.ports.length ? PAD : 4);
  node.children.forEach(measure);
  const kids = node.children.reduce((s, c) => s + c._span, 0) + GAP_X * Math.max(0, node.children.length - 1);
  node._span = Math.max(node._w, kids);
}

function place(node, left, top) {
  node._x = left + (node._span - node._w) / 2;
  node._y = top;
  const below = top + node._h + GAP_Y;
  const kids = node.children.reduce((s, c) => s + c._span, 0) + GAP_X * Math.max(0, node.children.length - 1);
  let x = left + (node._span - kids) / 2;
  let bottom = top + node._h;
  for (const c of node.children) {
    bottom = Math.max(bottom, place(c, x, below));
    x += c._span + GAP_X;
  }
  return bottom;
}

function draw(svg, node) {
  const g = el("g", { class: "bt-node", "data-path": node.path, "data-tag": node.tag });
  g.appendChild(el("rect", { x: node._x, y: node._y, width: node._w, height: node._h, rx: 6,
    fill: "#fff", stroke: COLORS[node.kind] || "#6b7280", "stroke-width": 1.5 }));
  g.appendChild(el("rect", { x: node._x, y: node._y, width: node._w, height: TITLE, rx: 6,
    fill: COLORS[node.kind] || "#6b7280" }));
  const title = node.name ? `${node.tag} (${node.name})` : node.tag;
  g.appendChild(el("text", { class: "title", x: node._x + PAD, y: node._y + 15 }, title));
  node.ports.forEach(([name, value, status], i) => {
    const y = node._y + TITLE + i * ROW + 4;
    if (status) {
      g.appendChild(el("rect", { class: `port-${status}`, x: node._x + 2, y, width: node._w - 4, height: ROW }));
    }
    const row = el("g", { class: `port ${status || ""}`.trim(), "data-port": name });
    row.appendChild(el("text", { class: "port-name", x: node._x + PAD, y: y + 12 }, name));
    row.appendChild(el("text", { class: "port-value", x: node._x + 2 * PAD + node._nameW, y: y + 12 }, value));
    g.appendChild(row);
  });
  svg.appendChild(g);
  for (const c of node.children) {
    const x1 = node._x + node._w / 2, y1 = node._y + node._h;
    const x2 = c._x + c._w / 2, y2 = c._y, ym = (y1 + y2) / 2;
    svg.insertBefore(el("path", { class: "edge", d: `M${x1},${y1} C${x1},${ym} ${x2},${ym} ${x2},${y2}` }), svg.firstChild);
    draw(svg, c);
  }
}

export function renderTree(svg, tree) {
  while (svg.firstChild) svg.removeChild(svg.firstChild);
  if (!tree) return;
  const root = tree.root;
  measure(root);
  const bottom = place(root, PAD, PAD);
  const width = root._span + 2 * PAD, height = bottom + PAD;
  svg.setAttribute("viewBox", `0 0 ${width} ${height}`);
  svg.setAttribute("width", width);
  svg.setAttribute("height", height);
  draw(svg, root);
}
