# A goal in the open, 100 mm above a shelf and 600 mm in front of the
# manikin, with no task.gap. Expected: success. Nothing stands between the
# hand and the goal (the shelf's top is at z = 810, the goal at 900), and it
# is within reach: the fingertip got to 0.04 mm of it. The sphere path's last
# waypoint that sees the goal with the hand clear (p_T) lies about 10 mm
# short of it, so the rule "at least 20 mm past p_T" alone could never be
# met: a goal nearer p_T than 20 mm counts as reached at its own depth less
# the reached tolerance (docs/STUDY_FORMAT.md, `success`). Before that rule
# this study read "no plan: ... the fingertip went 10 mm past p_T without
# touching anything ... success needs 20 mm".
study: goal_in_the_open
scene:
  obstacles:
    - name: shelf
      shape: box
      size: [300, 600, 20]
      pose: {position: [650, 0, 800]}
task:
  hand: right
  goal: [600, -150, 900]
stack:
  ik: {plugin: gradient}
