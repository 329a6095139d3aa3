% lass field scene: depth of field. Written for lass (scenes/field/README.md). Z is up; the floor
% is z = 0. A thin-lens camera focuses on a teapot 7.0 units away; a sphere and a block close to
% the lens and a row of columns and balls far behind it are out of focus, as is most of the checker
% floor, so its squares blur into soft gradients in front and behind the sharp band at the focus
% distance. The image block asks for 4 samples per anti-aliasing sample (aa.samples): each grid
% sample traces 4 lens rays, so the blur is smooth at full depth and noisy where the sampler stops
% early. Sun and sky light, gaussian filter.

image {
  resolution 640 360
  aa 0 2
  samples 4
  filter gaussian
}

trace-depths {
  diff 1
  refl 1
  refr 0
}

% The eye is 7.0 from the teapot's middle, (0.3, 1.0, 0.45): fdist 7.0 focuses there.
camera {
  type thinlens
  eye 1.6 -5.9 0.95
  target 0.3 1.0 0.5
  up 0 0 1
  fov 40
  aspect 1.7778
  fdist 7.0
  lensr 0.09
}

light {
  type sunsky
  up 0 0 1
  east 0 1 0
  sundir -0.55 -0.45 0.62
  turbidity 3.5
  samples 4
}

shader { name floor_check type diffuse texture "../textures/checker.png" }
shader { name terracotta type diffuse diff 0.7 0.32 0.18 }
shader { name teapot_white type shiny diff 0.82 0.8 0.76 refl 0.12 }
shader { name slate type diffuse diff 0.28 0.32 0.38 }
shader { name sand type diffuse diff 0.8 0.7 0.5 }
shader { name moss type diffuse diff 0.3 0.48 0.22 }
shader { name plum type diffuse diff 0.45 0.16 0.38 }

% The floor: a 24 x 68 quad, one checker tile (4 x 4 squares) per 1.5 units.
object {
  shader floor_check
  type generic-mesh
  name floor
  points 4
    -12 -8 0
     12 -8 0
     12 60 0
    -12 60 0
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs vertex
    0 0
    16 0
    16 45.333
    0 45.333
}

% Near the lens (2 to 3 units away): a ball and a block, out of focus.
object { shader terracotta type sphere name near_ball c 0.55 -3.4 0.3 r 0.3 }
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
instance { name near_block geometry unit_box transform { scale 0.25 0.25 0.4 rotatez 20 translate 2.1 -3.0 0.4 } shader slate }

% In focus: the teapot and a ball beside it.
object {
  shader teapot_white
  transform { scaleu 0.0075 rotatez -35 translate 0.3 1.0 0 }
  type teapot
  name focus_teapot
  subdivs 6
  smooth true
}
object { shader moss type sphere name focus_ball c -1.2 0.6 0.3 r 0.3 }

% Far (12 to 20 units away): columns and balls.
object { shader sand transform { scale 0.18 0.18 1.2 translate -2.6 6.5 1.2 } type cylinder name far_col1 }
object { shader sand transform { scale 0.18 0.18 1.2 translate -0.8 8.0 1.2 } type cylinder name far_col2 }
object { shader sand transform { scale 0.18 0.18 1.2 translate 1.2 9.5 1.2 } type cylinder name far_col3 }
object { shader sand transform { scale 0.18 0.18 1.2 translate 3.4 11.0 1.2 } type cylinder name far_col4 }
object { shader plum type sphere name far_ball1 c -1.7 7.0 0.5 r 0.5 }
object { shader terracotta type sphere name far_ball2 c 2.3 10.0 0.6 r 0.6 }
object { shader slate type sphere name far_ball3 c 0.1 13.5 0.8 r 0.8 }
