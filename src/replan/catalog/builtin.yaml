# replan built-in object catalog (version 1). Units: metres, degrees for marker rpy.
# Body frames: tray on the centre of its top face (x right, y to the top edge, z up);
# every other object on the centre of its base, z up.
version: 1
objects:
  - name: hand
    kind: hand
    markers: [{id: 0, size_m: 0.04, xyz_m: [0.0, 0.0, 0.0]}]
  - name: table
    kind: table
    markers: [{id: 1, size_m: 0.08, xyz_m: [0.0, 0.0, 0.0]}]
    body: {shape: box, size_m: [1.2, 0.8, 0.05], origin: top, mass_kg: 20.0}
    interaction_points:
      center: [0.0, 0.0, 0.0]
  - name: tray
    markers: [{id: 2, size_m: 0.05, xyz_m: [0.0, 0.12, 0.0]}]
    body: {shape: box, size_m: [0.40, 0.30, 0.04], origin: top, mass_kg: 1.0}
    interaction_points:
      top-left corner: [-0.20, 0.15, 0.0]
      top-right corner: [0.20, 0.15, 0.0]
      bottom-left corner: [-0.20, -0.15, 0.0]
      bottom-right corner: [0.20, -0.15, 0.0]
      top-edge mid point: [0.0, 0.15, 0.0]
      bottom-edge mid point: [0.0, -0.15, 0.0]
      left-edge mid point: [-0.20, 0.0, 0.0]
      right-edge mid point: [0.20, 0.0, 0.0]
      center: [0.0, 0.0, 0.0]
  - name: sponge
    markers: [{id: 3, size_m: 0.03, xyz_m: [0.0, 0.0, 0.03]}]
    body: {shape: box, size_m: [0.09, 0.06, 0.03], mass_kg: 0.02}
    reference_point_m: [0.045, 0.0, 0.0]
  - name: glass
    markers: [{id: 4, size_m: 0.03, xyz_m: [0.0, -0.036, 0.06], rpy_deg: [90.0, 0.0, 0.0]}]
    body: {shape: cup, size_m: [0.078, 0.078, 0.12], wall_m: 0.004, mass_kg: 0.25}
    capacity_l: 0.3
    interaction_points:
      left rim: [-0.025, 0.0, 0.12]
      right rim: [0.025, 0.0, 0.12]
      center: [0.0, 0.0, 0.12]
      # on the table, 10 cm to the right of the glass's axis: a place to set an object down
      # beside the glass (a jug set down with its spout there stands clear of the glass)
      beside: [0.10, 0.0, 0.0]
    ip_aliases:
      beside: [next to, by the side of, alongside, by]
  - name: jug
    markers: [{id: 5, size_m: 0.04, xyz_m: [0.0, -0.056, 0.09], rpy_deg: [90.0, 0.0, 0.0]}]
    body: {shape: cup, size_m: [0.11, 0.11, 0.18], wall_m: 0.004, mass_kg: 0.3}
    reference_point_m: [-0.06, 0.0, 0.18]
    label_axis: tilting
    capacity_l: 1.0
    fill_l: 0.8
    spout_lip_m: 0.18
