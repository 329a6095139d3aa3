% lass scene: a still life on a checkered table top under a sun and sky. Written for lass.
% Thin columns, spheres of several materials and a teapot: edges between similar colours,
% a fine texture seen at a slant, reflections, refraction and soft shadows. Z is up.

image {
  resolution 480 270
  aa 0 2
  filter gaussian
}

trace-depths {
  diff 1
  refl 3
  refr 4
}

camera {
  type pinhole
  eye 1.2 -8.5 2.6
  target 0 0 0.8
  up 0 0 1
  fov 40
  aspect 1.7778
}

light {
  type sunsky
  up 0 0 1
  east 0 1 0
  sundir 0.75 -0.55 0.5
  turbidity 3
  samples 4
}

shader { name table type diffuse texture "textures/checker.png" }
shader { name ivory type diffuse diff 0.82 0.8 0.72 }
shader { name ivory_dark type diffuse diff 0.74 0.72 0.65 }
shader { name copper type shiny diff 0.7 0.35 0.2 refl 0.5 }
shader { name chrome type mirror refl 0.85 0.85 0.85 }
shader { name crystal type glass eta 1.45 color 0.95 0.98 1.0 }
shader { name plum type phong diff 0.35 0.08 0.3 spec 0.8 0.8 0.8 40 samples 2 }

object {
  shader table
  type generic-mesh
  name table_top
  points 4
    -6 -4 0
     6 -4 0
     6  6 0
    -6  6 0
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs vertex
    0 0
    12 0
    12 10
    0 10
}

% A colonnade of thin columns, alternating two close shades of ivory.
object { shader ivory transform { scale 0.05 0.05 1.6 translate -2.6 2.0 0 } type cylinder name col1 }
object { shader ivory_dark transform { scale 0.05 0.05 1.6 translate -2.0 2.2 0 } type cylinder name col2 }
object { shader ivory transform { scale 0.05 0.05 1.6 translate -1.4 2.4 0 } type cylinder name col3 }
object { shader ivory_dark transform { scale 0.05 0.05 1.6 translate -0.8 2.6 0 } type cylinder name col4 }
object { shader ivory transform { scale 0.05 0.05 1.6 translate -0.2 2.8 0 } type cylinder name col5 }
object { shader ivory_dark transform { scale 0.05 0.05 1.6 translate 0.4 3.0 0 } type cylinder name col6 }

object { shader copper type sphere name copper_ball c -1.6 0.2 0.7 r 0.7 }
object { shader chrome type sphere name chrome_ball c 0.2 -0.9 0.5 r 0.5 }
object { shader crystal type sphere name crystal_ball c 1.5 -1.4 0.45 r 0.45 }
object { shader plum type sphere name plum_ball c 2.6 0.9 0.8 r 0.8 }

object {
  shader ivory
  transform { scaleu 0.009 rotatez 30 translate 0.9 0.9 0 }
  type teapot
  name teapot
  subdivs 6
  smooth true
}

% A back wall closes the view.
shader { name wall type diffuse diff 0.55 0.6 0.68 }
object {
  shader wall
  type generic-mesh
  name back_wall
  points 4
    -12 6 0
     12 6 0
     12 6 8
    -12 6 8
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs none
}
