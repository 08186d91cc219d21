# rail7: an under-slung 7-axis robot, the testbed's kind. Joint 1 is a carriage
# on an overhead rail along the robot frame's x axis (y = 0, 2.4 m up); it
# carries an inverted 6-axis arm (UR5 DH parameters, base pointing down).
# Standard DH per joint: Rz(theta) Tz(d) Tx(a) Rx(alpha); q adds to theta
# (revolute, degrees in this file) or d (prismatic, metres).
name: rail7
# Frame 0: on the rail at x = 0, z0 along +x (the rail axis), x0 along +y. The
# carriage runs 0.109 m beside y = 0 (the arm's shoulder offset d4), so that the
# TCP itself travels on y = 0.
base: {x: 0.0, y: -0.10915, z: 2.4, roll_deg: 90, pitch_deg: 0, yaw_deg: 90}
joints:
  - {name: rail,     type: prismatic, theta_deg: 0, d: 0.0,      a: 0.0,      alpha_deg: 90, min: -3.0, max: 3.0}
  - {name: waist,    type: revolute,  theta_deg: 0, d: 0.089159, a: 0.0,      alpha_deg: 90, min_deg: -360, max_deg: 360}
  - {name: shoulder, type: revolute,  theta_deg: 0, d: 0.0,      a: -0.425,   alpha_deg: 0,  min_deg: -360, max_deg: 360}
  - {name: elbow,    type: revolute,  theta_deg: 0, d: 0.0,      a: -0.39225, alpha_deg: 0,  min_deg: -180, max_deg: 180}
  - {name: wrist1,   type: revolute,  theta_deg: 0, d: 0.10915,  a: 0.0,      alpha_deg: 90, min_deg: -360, max_deg: 360}
  - {name: wrist2,   type: revolute,  theta_deg: 0, d: 0.09465,  a: 0.0,      alpha_deg: -90, min_deg: -360, max_deg: 360}
  - {name: wrist3,   type: revolute,  theta_deg: 0, d: 0.0823,   a: 0.0,      alpha_deg: 0,  min_deg: -360, max_deg: 360}
# Working posture of the shuttle program: the upper arm and forearm reach
# along +x, the tool points straight down, 1.37 m up; only the rail moves.
# At rail 0 the TCP is at (0.0783, 0, 1.3708).
home: [0.0, 90.0, -60.0, -60.0, -150.0, -90.0, 0.0]
tcp: {frame: 7, offset: [0.0, 0.0, 0.15]}
# Named points become ROBOT_CIRCLES (projected on the floor plane).
points:
  - {name: tool,    frame: 7, offset: [0.0, 0.0, 0.15], radius_m: 0.10}
  - {name: forearm, frame: 4, offset: [0.196, 0.0, 0.0], radius_m: 0.08}
  - {name: elbow,   frame: 3, offset: [0.0, 0.0, 0.0],   radius_m: 0.10}
  - {name: base,    frame: 2, offset: [0.0, 0.0, 0.0],   radius_m: 0.20}
