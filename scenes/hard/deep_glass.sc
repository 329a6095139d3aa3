% lass hard scene: deep reflection and refraction. Nested glass spheres and two facing mirrors
% with trace depths of 10, in front of a striped wall, so rays bounce and bend many times.
image { resolution 48 36 aa 0 2 filter gaussian }
trace-depths { diff 1 refl 10 refr 10 }
background { color 0.15 0.15 0.2 }
camera { type pinhole eye 0 -5 0.6 target 0 0 0.5 up 0 0 1 fov 45 aspect 1.3333 }
light { type point color 1 1 1 power 150 p 1 -3 4 }
shader { name glass type glass eta 1.5 color 0.95 1 0.95 }
shader { name inner type glass eta 1.33 color 1 0.9 0.9 }
shader { name mirror type mirror refl 0.95 0.95 0.95 }
shader { name stripes type diffuse texture "textures/fine_checker.png" }
shader { name floor type diffuse diff 0.5 0.45 0.4 }
object { shader glass type sphere name outer_ball c -0.4 0 0.6 r 0.6 }
object { shader inner type sphere name inner_ball c -0.4 0 0.6 r 0.35 }
object { shader glass type sphere name small_ball c 0.6 -0.6 0.3 r 0.3 }
object {
  shader mirror
  type generic-mesh
  name mirror_left
  points 4
    -2 -2 0
    -2  2 0
    -2  2 2
    -2 -2 2
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs none
}
object {
  shader mirror
  type generic-mesh
  name mirror_right
  points 4
    1.8 -2 0
    1.8  2 0
    1.8  2 2
    1.8 -2 2
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs none
}
object {
  shader stripes
  type generic-mesh
  name back
  points 4
    -2 2 0
     2 2 0
     2 2 2
    -2 2 2
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs vertex
    0 0
    0.25 0
    0.25 0.25
    0 0.25
}
object { shader floor type plane name ground p 0 0 0 n 0 0 1 }
