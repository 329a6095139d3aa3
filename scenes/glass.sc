% lass test scene: a glass sphere in front of a checkered wall.
image { resolution 64 48 aa 0 2 filter box }
trace-depths { diff 1 refl 4 refr 4 }
background { color 0.2 0.2 0.2 }
camera { type pinhole eye 0 -5 0.2 target 0 0 0 up 0 0 1 fov 45 aspect 1.3333 }
light { type point color 1 1 1 power 200 p -2 -4 3 }
shader { name wall type diffuse texture "textures/checker.png" }
shader { name glass type glass eta 1.5 color 1 1 1 }
object {
  shader wall
  type generic-mesh
  name wall_mesh
  points 4
    -4 2 -3
     4 2 -3
     4 2  3
    -4 2  3
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs vertex
    0 0
    4 0
    4 3
    0 3
}
object { shader glass type sphere name ball c 0 0 0 r 1 }
