# Expected verdict of each test-set study, decided from its geometry and the built-in hand's
# dimensions before any planner ran (the argument is the comment block at the top of each study).
# Written by configs/tests/tools/make_test_studies.py; read by tests/studies/CMakeLists.txt and
# bench/seeds.py. model_limited: the verdict follows from the rigid hand model, not from real hands.
studies:
  panel_horizontal_slot_35.yaml:
    expected: success
    why: "fingers 20.1 mm thick, 7.4 mm clear each side in the 35 mm slot; even the 32.9 mm palm fits"
  panel_horizontal_slot_45.yaml:
    expected: success
    why: "fingers 20.1 mm thick, 12.4 mm clear each side in the 45 mm slot; even the 32.9 mm palm fits"
  panel_horizontal_slot_60.yaml:
    expected: success
    why: "fingers 20.1 mm thick, 19.9 mm clear each side in the 60 mm slot; even the 32.9 mm palm fits"
  panel_vertical_slot_35.yaml:
    expected: success
    why: "fingers 20.1 mm thick, 7.4 mm clear each side in the 35 mm slot; even the 32.9 mm palm fits"
  panel_vertical_slot_45.yaml:
    expected: success
    why: "fingers 20.1 mm thick, 12.4 mm clear each side in the 45 mm slot; even the 32.9 mm palm fits"
  panel_vertical_slot_60.yaml:
    expected: success
    why: "fingers 20.1 mm thick, 19.9 mm clear each side in the 60 mm slot; even the 32.9 mm palm fits"
  panel_slot_50_near_edge.yaml:
    expected: success
    why: "fingers 20.1 mm thick, 15 mm clear each side in the 50 mm slot; the 30 mm web is beside the slot's end, not in the way"
  panel_round_hole_60.yaml:
    expected: no_plan
    why: "model-limited: the rigid finger row is 73.5 mm broad where it crosses the plate, > 60 mm; a real hand passes (ISO 13857)"
    model_limited: true
  panel_round_hole_120.yaml:
    expected: success
    why: "fingers need a 73.6 mm round hole, palm with thumb 99.4 mm: both fit 120 mm"
  panel_square_hole_60.yaml:
    expected: success
    why: "on the diagonal the fingers need a 53.0 mm square at p_G (56.4 at the gap's deepest) < 60 mm"
  panel_square_hole_120.yaml:
    expected: success
    why: "fingers 73.5 x 20.1 mm, palm with thumb 99 x 32.9 mm: both fit the 120 mm square"
  shelf_round_hole_60.yaml:
    expected: no_plan
    why: "model-limited: the rigid finger row is 73.5 mm broad where it crosses the plate, > 60 mm; a real hand passes (ISO 13857)"
    model_limited: true
  shelf_round_hole_120.yaml:
    expected: success
    why: "fingers need a 73.6 mm round hole, palm with thumb 99.4 mm: both fit 120 mm"
  shelf_square_hole_60.yaml:
    expected: success
    why: "on the diagonal the fingers need a 53.0 mm square at p_G (56.4 at the gap's deepest) < 60 mm"
  shelf_square_hole_120.yaml:
    expected: success
    why: "fingers 73.5 x 20.1 mm, palm with thumb 99 x 32.9 mm: both fit the 120 mm square"
  panel_horizontal_slot_11.yaml:
    expected: no_plan
    why: "this manikin's middle fingertip is 16 mm thick (thinnest finger part 13.6 mm) > 11 mm; only the 10 mm sphere passes"
  panel_round_hole_14.yaml:
    expected: no_plan
    why: "this manikin's middle fingertip is 16 mm thick > 14 mm hole; only the 10 mm sphere passes"
