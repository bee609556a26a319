// The twin's verdict: PASS/FAIL, reasons, metrics, plots (PNG) and a 3D trajectory (plotly,
// loaded from the local /vendor route; the page still works when it is missing).

const $ = (id) => document.getElementById(id);

function text(tag, value, attrs = {}) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  e.textContent = value;
  return e;
}

function fmt(v) {
  if (typeof v === "number") return Number.isInteger(v) ? String(v) : v.toPrecision(4);
  if (typeof v === "boolean") return v ? "yes" : "no";
  return String(v);
}

export function renderVerify(report) {
  const verdict = $("verdict");
  const plot = $("traj3d");
  if (!report) {
    verdict.textContent = "";
    verdict.className = "verdict";
    $("reasons").replaceChildren();
    $("metrics").replaceChildren();
    $("plots").replaceChildren();
    if (window.Plotly) window.Plotly.purge(plot);
    return;
  }
  verdict.textContent = `${report.passed ? "PASS" : "FAIL"} (version ${report.version})`;
  verdict.className = `verdict ${report.passed ? "pass" : "fail"}`;
  const reasons = report.reasons.length ? report.reasons : ["the twin found no problem"];
  $("reasons").replaceChildren(...reasons.map((r) => text("li", r)));
  const liquid = ["poured_ml", "spilled_ml", "overflow_ml", "glass_ml", "jug_ml"];
  const pours = liquid.some((k) => report.metrics[k]);
  const shown = Object.entries(report.metrics).filter(([k]) => pours || !liquid.includes(k));
  $("metrics").replaceChildren(...shown.map(([k, v]) => {
    const tr = document.createElement("tr");
    tr.append(text("th", k), text("td", fmt(v)));
    return tr;
  }));
  $("plots").replaceChildren(...report.plots.map((url) => {
    const img = document.createElement("img");
    img.src = url;
    img.alt = url.split("/").pop();
    return img;
  }));
  const traj = report.trajectory;
  if (!traj || !window.Plotly) { plot.replaceChildren(); return; }
  const line = (pts, name, dash) => ({
    type: "scatter3d", mode: "lines", name,
    x: pts.map((p) => p[0]), y: pts.map((p) => p[1]), z: pts.map((p) => p[2]), line: { width: 5, dash },
  });
  const data = [line(traj.desired, "desired"), line(traj.actual, "actual")];
  if (traj.outline?.length) {
    data.unshift({ ...line(traj.outline, "reference object"), line: { width: 2, color: "#9ca3af" } });
  }
  if (traj.targets?.length) {
    data.push({ type: "scatter3d", mode: "markers+text", name: "target poses",
      x: traj.targets.map((p) => p[0]), y: traj.targets.map((p) => p[1]), z: traj.targets.map((p) => p[2]),
      text: traj.targets.map((_, i) => `TP${i + 1}`), marker: { size: 4 } });
  }
  window.Plotly.react(plot, data, {
    margin: { l: 0, r: 0, t: 24, b: 0 }, title: { text: `${traj.frame || ""} [m]`, font: { size: 12 } },
    scene: { aspectmode: "data", xaxis: { title: "x" }, yaxis: { title: "y" }, zaxis: { title: "z" } },
  }, { displaylogo: false, responsive: true });
}
