# Test tracks of the highway town (training town). Points are world x, y in metres; each
# variant is projected onto its lane sequence. Lanes: 0 = rightmost of the eastbound carriageway.
town: highway
tracks:
  A:
    kind: straight
    description: eastbound, the 400 m straight between the two curves
    variants:
      - {edges: [eb_c], lane: 0, start: [1359, 470], end: [1359, 830]}
      - {edges: [eb_c], lane: 1, start: [1359, 470], end: [1359, 830]}
      - {edges: [eb_c], lane: 2, start: [1359, 470], end: [1359, 830]}
      - {edges: [eb_c], lane: 3, start: [1359, 470], end: [1359, 830]}
  B:
    kind: one_turn
    description: eastbound through the first 90 deg left curve (R 450 m)
    variants:
      - {edges: [eb_c], lane: 0, start: [760, -9], end: [1359, 700]}
      - {edges: [eb_c], lane: 1, start: [760, -9], end: [1359, 700]}
      - {edges: [eb_c], lane: 2, start: [760, -9], end: [1359, 700]}
      - {edges: [eb_c], lane: 3, start: [760, -9], end: [1359, 700]}
  C:
    kind: two_turns
    description: eastbound through both curves, left then right
    variants:
      - {edges: [eb_c], lane: 0, start: [760, -9], end: [2300, 1291]}
      - {edges: [eb_c], lane: 1, start: [760, -9], end: [2300, 1291]}
      - {edges: [eb_c], lane: 2, start: [760, -9], end: [2300, 1291]}
      - {edges: [eb_c], lane: 3, start: [760, -9], end: [2300, 1291]}
  J:
    kind: junction
    description: take an off-ramp, then turn right into the local block (needs route commands)
    variants:
      - {edges: [eb_a, eb_exit, s13], lane: 0, start: [60, -14], end: [420, -180]}
      - {edges: [wb_a, wb_exit, n13], lane: 0, start: [2640, 1314], end: [2330, 1480]}
