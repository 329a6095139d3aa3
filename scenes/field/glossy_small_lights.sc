% lass field scene: glossy things under small lights. Written for lass (scenes/field/README.md).
% Z is up; the floor is z = 0. Two small triangular area lights (a warm key, a cool back light)
% hang above a Ward sphere, a brushed (anisotropic Ward) teapot, a sharp phong sphere and two phong
% boxes on a grey floor before a back wall. Nothing else lights the set: no sky, no GI. The point
% is the highlights: each light is a small bright blob on every glossy surface, a few pixels wide
% on the phong ball (exponent 400) and smeared along the teapot's brushing; the lights sample 16
% times and the glossy shaders 4 times per hit, as users' scenes do. Mitchell filter.

image {
  resolution 640 360
  aa 0 2
  filter mitchell
}

trace-depths {
  diff 1
  refl 1
  refr 0
}

camera {
  type pinhole
  eye 0.7 -7.6 2.6
  target 0 0.2 0.65
  up 0 0 1
  fov 42
  aspect 1.7778
}

% Lights: two small triangles (about 0.35 on a side) facing down (the winding gives the normal
% -z), one-sided. Sunflow samples a mesh light per triangle, so a triangle at samples 16 costs what
% a quad at samples 8 would: the two cost 32 shadow rays per shaded point.
light {
  type meshlight
  name key_warm
  emit 1 0.9 0.75
  radiance 520
  samples 16
  points 3
    -2.2 -0.7 3.6
    -2.0 -0.35 3.6
    -1.8 -0.7 3.6
  triangles 1
    0 1 2
}

light {
  type meshlight
  name back_cool
  emit 0.8 0.88 1
  radiance 420
  samples 16
  points 3
    0.9 1.8 3.3
    1.1 2.15 3.3
    1.3 1.8 3.3
  triangles 1
    0 1 2
}

shader { name floor_grey type diffuse diff 0.5 0.5 0.48 }
shader { name wall_grey type diffuse diff 0.42 0.43 0.46 }
shader { name ward_red type ward diff 0.35 0.05 0.04 spec 0.5 0.45 0.4 rough 0.06 0.06 samples 4 }
shader { name brushed_gold type ward diff 0.25 0.17 0.05 spec 0.7 0.55 0.3 rough 0.03 0.18 samples 4 }
shader { name phong_navy type phong diff 0.04 0.07 0.22 spec 1 1 1 400 samples 4 }
shader { name phong_jade type phong diff 0.08 0.3 0.18 spec 0.8 0.8 0.8 250 samples 4 }
shader { name phong_ivory type phong diff 0.6 0.58 0.52 spec 0.6 0.6 0.6 200 samples 4 }

object {
  shader floor_grey
  type plane
  p 0 0 0
  n 0 0 1
}

object {
  shader wall_grey
  type plane
  p 0 3.5 0
  n 0 -1 0
}

object { shader ward_red type sphere name ward_ball c -1.75 0.1 0.75 r 0.75 }
object { shader phong_navy type sphere name phong_ball c 0.15 -1.15 0.45 r 0.45 }

% The teapot spans about (-120..141, -80..80, 0..120): scaled to about 2.3 x 1.4 x 1.05.
object {
  shader brushed_gold
  transform { scaleu 0.0088 rotatez -30 translate 1.5 0.6 0 }
  type teapot
  name brushed_teapot
  subdivs 6
  smooth true
}

% Two boxes: a unit cube (-1..1) placed by instances.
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
instance { name box_jade geometry unit_box transform { scale 0.35 0.35 0.35 rotatez 25 translate -0.35 1.3 0.35 } shader phong_jade }
instance { name box_ivory geometry unit_box transform { scale 0.22 0.22 0.22 rotatez -15 translate 1.35 -1.45 0.22 } shader phong_ivory }
