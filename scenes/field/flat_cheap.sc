% lass field scene: the cheap case, a plaster stage. Written for lass (scenes/field/README.md).
% Z is up; the floor is z = 0. A floor, a back wall and a side wall at an angle, two broad low
% steps running across the view and a tall panel leaning on the back wall, all diffuse in close
% shades of plaster and stone. One point light high on the left casts the only hard lines, the
% steps' and the panel's shadows, and its fall-off shades each surface in a slow gradient;
% Sunflow's fake GI (no rays, no noise) lifts the shadows off black. Most of the frame is large
% smooth areas, where a contrast rule stops at the pixel corners: the rule should need 1.2 to 2
% samples per pixel. Triangle filter.

image {
  resolution 640 360
  aa 0 2
  filter triangle
}

trace-depths {
  diff 1
  refl 0
  refr 0
}

camera {
  type pinhole
  eye -1.8 -7.5 2.4
  target 0.4 0.5 1.1
  up 0 0 1
  fov 52
  aspect 1.7778
}

gi {
  type fake
  up 0 0 1
  sky 0.36 0.36 0.38
  ground 0.16 0.15 0.14
}

% One point light high on the left, a little in front of the steps: its fall-off gives every surface a
% slow gradient.
light {
  type point
  color 1 0.96 0.9
  power 1100
  p -6.5 -0.5 5
}

shader { name floor_stone type diffuse diff 0.6 0.57 0.52 }
shader { name wall_plaster type diffuse diff 0.7 0.67 0.62 }
shader { name side_plaster type diffuse diff 0.66 0.64 0.6 }
shader { name step_low type diffuse diff 0.64 0.61 0.56 }
shader { name step_high type diffuse diff 0.68 0.65 0.6 }
shader { name panel_cream type diffuse diff 0.74 0.7 0.62 }

object {
  shader floor_stone
  type generic-mesh
  name floor
  points 4
    -12 -12 0
     12 -12 0
     12   3 0
    -12   3 0
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs none
}

object {
  shader wall_plaster
  type generic-mesh
  name back_wall
  points 4
    -12 3 0
     12 3 0
     12 3 6
    -12 3 6
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs none
}

% The side wall on the right, turned 25 degrees towards the camera.
object {
  shader side_plaster
  type generic-mesh
  name side_wall
  points 4
    3.4 3 0
    6.4 -3.4 0
    6.4 -3.4 6
    3.4 3 6
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs none
}

object {
  noinstance
  type generic-mesh
  name unit_box
  points 8
    -1 -1 -1   1 -1 -1   1 1 -1   -1 1 -1
    -1 -1  1   1 -1  1   1 1  1   -1 1  1
  triangles 12
    0 2 1  0 3 2   4 5 6  4 6 7
    0 1 5  0 5 4   1 2 6  1 6 5
    2 3 7  2 7 6   3 0 4  3 4 7
  normals none
  uvs none
}

% Two broad steps along the back wall: the lower one deep, the upper one on top of it.
instance { name step_1 geometry unit_box transform { scale 4.5 1.1 0.2 translate -1 1.9 0.2 } shader step_low }
instance { name step_2 geometry unit_box transform { scale 4.5 0.55 0.2 translate -1 2.45 0.6 } shader step_high }

% A tall thin panel leaning on the back wall, standing on the upper step.
instance { name panel geometry unit_box transform { scale 0.9 0.04 1.3 rotatex -8 translate 1.1 2.8 2.05 } shader panel_cream }
