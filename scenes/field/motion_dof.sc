% lass field scene: motion blur and depth of field at once. Written for lass
% (scenes/field/README.md). Z is up; the floor is z = 0. A thin-lens camera (its shutter open from
% time 0 to 1) focuses on a glossy teapot; a Ward ball rolls across in front of it and a box slides
% behind it, both moving during the shutter, so they smear along their paths and are out of focus
% as well. The image block asks for 2 samples per anti-aliasing sample: each grid sample traces 2
% rays, each at its own lens point and time. One small triangular area light (samples 16) lights
% the set; a dim fake GI keeps the shadows off black. Gaussian filter.

image {
  resolution 640 360
  aa 0 2
  samples 2
  filter gaussian
}

trace-depths {
  diff 1
  refl 1
  refr 0
}

% The eye is 6.0 from the teapot's middle, (0, 0.5, 0.5): fdist 6.0 focuses there.
camera {
  type thinlens
  shutter 0 1
  eye 1.2 -5.3 1.6
  target 0 0.5 0.5
  up 0 0 1
  fov 42
  aspect 1.7778
  fdist 6.0
  lensr 0.06
}

gi {
  type fake
  up 0 0 1
  sky 0.16 0.17 0.2
  ground 0.06 0.06 0.06
}

% The light: a triangle about 0.45 on a side, 3.8 above the floor, facing down.
light {
  type meshlight
  name key
  emit 1 0.93 0.82
  radiance 380
  samples 16
  points 3
    -1.6 -1.4 3.8
    -1.35 -1.0 3.8
    -1.1 -1.4 3.8
  triangles 1
    0 1 2
}

shader { name floor_tan type diffuse diff 0.55 0.5 0.42 }
shader { name wall_blue type diffuse diff 0.3 0.36 0.45 }
shader { name teapot_glossy type ward diff 0.1 0.25 0.12 spec 0.6 0.6 0.6 rough 0.07 0.07 samples 2 }
shader { name ball_glossy type ward diff 0.45 0.08 0.05 spec 0.5 0.5 0.5 rough 0.05 0.05 samples 2 }
shader { name box_phong type phong diff 0.7 0.6 0.2 spec 0.6 0.6 0.6 150 samples 2 }

object {
  shader floor_tan
  type plane
  p 0 0 0
  n 0 0 1
}

object {
  shader wall_blue
  type plane
  p 0 4 0
  n 0 -1 0
}

object {
  shader teapot_glossy
  transform { scaleu 0.0085 rotatez -30 translate 0 0.5 0 }
  type teapot
  name teapot
  subdivs 6
  smooth true
}

% The ball (a unit sphere, scaled) moves 0.6 to the right during the shutter, 1.7 units in front of the teapot.
object {
  shader ball_glossy
  transform steps 2 times 0 1
    { scaleu 0.32 translate -1.25 -1.2 0.32 }
    { scaleu 0.32 translate -0.65 -1.2 0.32 }
  type sphere
  name rolling_ball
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

% The box slides 0.6 to the left during the shutter, 2 units behind the teapot.
instance {
  name sliding_box
  geometry unit_box
  transform steps 2 times 0 1
    { scale 0.3 0.3 0.3 rotatez 20 translate 2.0 2.5 0.3 }
    { scale 0.3 0.3 0.3 rotatez 20 translate 1.4 2.5 0.3 }
  shader box_phong
}
