% lass scene: a room lit through a barred window. Written for lass. Z is up; the floor is z = 0.
% A small, bright area light outside (the sun) shines through a grille of thin bars onto a
% glossy plank floor: striped shadows, sharp near the wall and softer away from it, and their
% blurred reflection. A printed notice of 1-pixel glyphs hangs on the back wall (fine texture),
% skirting boards and a picture frame give long thin edges between similar colours. The fill
% light of the room is Sunflow's fake GI (no rays), so the noise is the light's and the floor's.
% Textures are written by scripts/make_interior_textures.py.

image {
  resolution 640 360
  aa 0 2
  filter gaussian
}

trace-depths {
  diff 1
  refl 2
  refr 0
}

camera {
  type pinhole
  eye 2.3 -2.6 1.55
  target -1.2 2.8 0.95
  up 0 0 1
  fov 62
  aspect 1.7778
}

% Seen through the window: a pale sky.
background { color 0.62 0.74 0.92 }

% Light bounced off the sunlit floor reaches the ceiling: "sky" is the downward-facing fill here.
gi {
  type fake
  up 0 0 -1
  sky 0.42 0.37 0.31
  ground 0.2 0.2 0.21
}

% The sun: a 0.14 x 0.14 panel 8.5 units outside the window, facing it.
light {
  type meshlight
  name sun
  emit 1 0.93 0.8
  radiance 75000
  samples 4
  points 4
    -8.999 -1.519 6.656
    -8.930 -1.641 6.656
    -9.001 -1.681 6.544
    -9.070 -1.559 6.544
  triangles 2
    0 1 2
    0 2 3
}

shader { name planks type uber diff 0.6 0.6 0.6 diff.texture "textures/planks.png" diff.blend 1 spec 0.22 0.22 0.22 glossy 0.08 samples 4 }
shader { name plaster type diffuse diff 0.82 0.76 0.66 }
shader { name plaster_green type diffuse diff 0.52 0.6 0.55 }
shader { name ceiling_white type diffuse diff 0.86 0.86 0.84 }
shader { name paint_white type diffuse diff 0.9 0.89 0.86 }
shader { name iron type phong diff 0.05 0.05 0.05 spec 0.5 0.5 0.5 30 samples 1 }
shader { name notice type diffuse texture "textures/notice.png" }
shader { name frame_dark type shiny diff 0.1 0.07 0.05 refl 0.15 }
shader { name walnut type shiny diff 0.3 0.17 0.09 refl 0.1 }
shader { name vase_blue type phong diff 0.05 0.15 0.45 spec 0.7 0.7 0.7 50 samples 2 }
shader { name book_red type diffuse diff 0.55 0.1 0.08 }
shader { name book_ochre type diffuse diff 0.7 0.52 0.18 }
shader { name book_grey type diffuse diff 0.35 0.37 0.4 }

% A unit cube (-1..1 on each axis), placed by instances as the boxes of the room.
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

% The room: x -3..3, y -3..5, z 0..2.8.
object {
  shader planks
  type generic-mesh
  name floor
  points 4
    -3 -3 0
     3 -3 0
     3  5 0
    -3  5 0
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs vertex
    0 0
    4 0
    4 5.333
    0 5.333
}

object {
  shader ceiling_white
  type generic-mesh
  name ceiling
  points 4
    -3 -3 2.8
     3 -3 2.8
     3  5 2.8
    -3  5 2.8
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs none
}

object {
  shader plaster
  type generic-mesh
  name back_and_front_walls
  points 8
    -3  5 0
     3  5 0
     3  5 2.8
    -3  5 2.8
    -3 -3 0
     3 -3 0
     3 -3 2.8
    -3 -3 2.8
  triangles 4
    0 1 2
    0 2 3
    4 5 6
    4 6 7
  normals none
  uvs none
}

object {
  shader plaster_green
  type generic-mesh
  name right_wall
  points 4
    3 -3 0
    3  5 0
    3  5 2.8
    3 -3 2.8
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs none
}

% The left wall, 0.2 thick, with a window opening y 0.6..3.0, z 0.8..2.3: four panels around
% the opening on the room side, the same on the outside, and the four reveals between them.
object {
  shader plaster
  type generic-mesh
  name left_wall
  points 32
    -3 -3 0      -3 5 0      -3 5 0.8    -3 -3 0.8
    -3 -3 2.3    -3 5 2.3    -3 5 2.8    -3 -3 2.8
    -3 -3 0.8    -3 0.6 0.8  -3 0.6 2.3  -3 -3 2.3
    -3 3.0 0.8   -3 5 0.8    -3 5 2.3    -3 3.0 2.3
    -3.2 -3 0    -3.2 5 0    -3.2 5 0.8  -3.2 -3 0.8
    -3.2 -3 2.3  -3.2 5 2.3  -3.2 5 2.8  -3.2 -3 2.8
    -3.2 -3 0.8  -3.2 0.6 0.8 -3.2 0.6 2.3 -3.2 -3 2.3
    -3.2 3.0 0.8 -3.2 5 0.8  -3.2 5 2.3  -3.2 3.0 2.3
  triangles 16
    0 1 2   0 2 3     4 5 6   4 6 7
    8 9 10  8 10 11   12 13 14  12 14 15
    16 17 18  16 18 19   20 21 22  20 22 23
    24 25 26  24 26 27   28 29 30  28 30 31
  normals none
  uvs none
}

object {
  shader paint_white
  type generic-mesh
  name window_reveals
  points 16
    -3.2 0.6 2.3   -3 0.6 2.3   -3 3.0 2.3   -3.2 3.0 2.3
    -3.2 0.6 0.8   -3 0.6 0.8   -3 0.6 2.3   -3.2 0.6 2.3
    -3.2 3.0 0.8   -3 3.0 0.8   -3 3.0 2.3   -3.2 3.0 2.3
    -3.25 0.5 0.8  -2.9 0.5 0.8 -2.9 3.1 0.8 -3.25 3.1 0.8
  triangles 8
    0 1 2   0 2 3   4 5 6   4 6 7
    8 9 10  8 10 11  12 13 14  12 14 15
  normals none
  uvs none
}

% The sill's front edge.
instance { name sill_edge geometry unit_box transform { scale 0.02 1.3 0.03 translate -2.92 1.8 0.77 } shader paint_white }

% The grille: 17 thin vertical bars 0.14 apart and two cross bars, in the middle of the opening.
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 0.68 1.55 } type cylinder name bar01 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 0.82 1.55 } type cylinder name bar02 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 0.96 1.55 } type cylinder name bar03 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 1.10 1.55 } type cylinder name bar04 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 1.24 1.55 } type cylinder name bar05 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 1.38 1.55 } type cylinder name bar06 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 1.52 1.55 } type cylinder name bar07 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 1.66 1.55 } type cylinder name bar08 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 1.80 1.55 } type cylinder name bar09 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 1.94 1.55 } type cylinder name bar10 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 2.08 1.55 } type cylinder name bar11 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 2.22 1.55 } type cylinder name bar12 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 2.36 1.55 } type cylinder name bar13 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 2.50 1.55 } type cylinder name bar14 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 2.64 1.55 } type cylinder name bar15 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 2.78 1.55 } type cylinder name bar16 }
object { shader iron transform { scale 0.016 0.016 0.75 translate -3.1 2.92 1.55 } type cylinder name bar17 }
object { shader iron transform { scale 0.015 0.015 1.2 rotatex 90 translate -3.1 1.8 1.15 } type cylinder name rail_low }
object { shader iron transform { scale 0.015 0.015 1.2 rotatex 90 translate -3.1 1.8 1.95 } type cylinder name rail_high }

% Skirting boards along the walls, a shade lighter than the plaster.
instance { name skirting_back geometry unit_box transform { scale 3 0.012 0.06 translate 0 4.988 0.06 } shader paint_white }
instance { name skirting_right geometry unit_box transform { scale 0.012 4 0.06 translate 2.988 1 0.06 } shader paint_white }
instance { name skirting_left geometry unit_box transform { scale 0.012 4 0.06 translate -2.988 1 0.06 } shader paint_white }

% A sideboard against the back wall, with books and a vase.
instance { name sideboard geometry unit_box transform { scale 1.1 0.24 0.4 translate 0.9 4.74 0.42 } shader walnut }
instance { name foot1 geometry unit_box transform { scale 0.03 0.03 0.01 translate 0.1 4.48 0.01 } shader walnut }
instance { name foot2 geometry unit_box transform { scale 0.03 0.03 0.01 translate 1.7 4.48 0.01 } shader walnut }
object { shader vase_blue type sphere name vase c 1.55 4.7 1.0 r 0.18 }
instance { name book1 geometry unit_box transform { scale 0.03 0.14 0.11 translate 0.10 4.78 0.93 } shader book_red }
instance { name book2 geometry unit_box transform { scale 0.025 0.13 0.1 translate 0.16 4.78 0.92 } shader book_ochre }
instance { name book3 geometry unit_box transform { scale 0.035 0.14 0.12 translate 0.225 4.78 0.94 } shader book_grey }
instance { name book4 geometry unit_box transform { scale 0.03 0.12 0.09 rotatey -18 translate 0.31 4.78 0.91 } shader book_red }

% The notice on the back wall above the sideboard (256 x 192 texture: a 1.2 x 0.9 page).
object {
  shader notice
  type generic-mesh
  name notice_page
  points 4
    0.3 4.985 1.25
    1.5 4.985 1.25
    1.5 4.985 2.15
    0.3 4.985 2.15
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs vertex
    0 0
    1 0
    1 1
    0 1
}
instance { name frame_bottom geometry unit_box transform { scale 0.64 0.012 0.025 translate 0.9 4.985 1.225 } shader frame_dark }
instance { name frame_top geometry unit_box transform { scale 0.64 0.012 0.025 translate 0.9 4.985 2.175 } shader frame_dark }
instance { name frame_left geometry unit_box transform { scale 0.025 0.012 0.475 translate 0.275 4.985 1.7 } shader frame_dark }
instance { name frame_right geometry unit_box transform { scale 0.025 0.012 0.475 translate 1.525 4.985 1.7 } shader frame_dark }
