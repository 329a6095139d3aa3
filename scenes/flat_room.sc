% lass scene: a minimalist room corner, the cheap bench case. Written for lass. Z is up; the floor
% is z = 0. Two bare walls meet a bare floor; a low plinth with a large ball on it and a block stand
% in the corner, and a canvas a shade off the wall's colour hangs on the back wall. Everything is
% diffuse and nothing is sampled: Sunflow's fake GI (a sky above and a ground below, no rays, no
% noise) and one point light, whose shadows are clean lines. Most pixels are big smooth gradients
% where Sunflow's contrast rule stops at the pixel corners; the edges left are the objects'
% outlines, the wall-floor seams, the canvas's border and the shadow lines. Bench size 640x360.

image {
  resolution 640 360
  aa 0 2
  filter gaussian
}

trace-depths {
  diff 1
  refl 0
  refr 0
}

camera {
  type pinhole
  eye 3.4 -4.2 1.9
  target -0.6 1.2 0.7
  up 0 0 1
  fov 55
  aspect 1.7778
}

gi {
  type fake
  up 0 0 1
  sky 0.55 0.55 0.58
  ground 0.18 0.17 0.16
}

light {
  type point
  color 1 0.95 0.88
  power 420
  p 3.5 -1.5 4.2
}

shader { name floor_oat type diffuse diff 0.62 0.58 0.52 }
shader { name wall_left type diffuse diff 0.78 0.76 0.72 }
shader { name wall_back type diffuse diff 0.72 0.74 0.76 }
shader { name plinth_white type diffuse diff 0.85 0.84 0.8 }
shader { name ball_clay type diffuse diff 0.72 0.45 0.32 }
shader { name canvas_sand type diffuse diff 0.8 0.72 0.6 }
shader { name block_sage type diffuse diff 0.45 0.55 0.48 }

% The floor, x -3..6, y -6..3.
object {
  shader floor_oat
  type generic-mesh
  name floor
  points 4
    -3 -6 0
     6 -6 0
     6  3 0
    -3  3 0
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs none
}

% The left wall, the plane x = -3.
object {
  shader wall_left
  type generic-mesh
  name left_wall
  points 4
    -3 -6 0
    -3  3 0
    -3  3 4
    -3 -6 4
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs none
}

% The back wall, the plane y = 3.
object {
  shader wall_back
  type generic-mesh
  name back_wall
  points 4
    -3 3 0
     6 3 0
     6 3 4
    -3 3 4
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs none
}

% A bare canvas hung on the back wall, a shade warmer than the wall: long edges of low contrast.
object {
  shader canvas_sand
  type generic-mesh
  name canvas
  points 4
    -0.3 2.99 1.3
    1.7 2.99 1.3
    1.7 2.99 2.5
    -0.3 2.99 2.5
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs none
}

% A unit cube (-1..1 on each axis), placed by instances as the plinth and the block.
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

% A low plinth in the corner, 2.4 x 1.2 x 0.5.
instance { name plinth geometry unit_box transform { scale 1.2 0.6 0.25 translate -1.4 1.8 0.25 } shader plinth_white }

% A large ball resting on the plinth.
object { shader ball_clay type sphere name ball c -1.6 1.8 1.2 r 0.7 }

% A squat block on the floor in front of the plinth, turned a little.
instance { name block geometry unit_box transform { scale 0.5 0.5 0.35 rotatez 28 translate 0.9 0.3 0.35 } shader block_sage }
