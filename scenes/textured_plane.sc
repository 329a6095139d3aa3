% lass test scene: a textured floor seen at a grazing angle (texture aliasing).
image { resolution 64 48 aa 0 2 filter box }
background { color 0.4 0.5 0.7 }
camera { type pinhole eye 0 -6 1.5 target 0 0 0 up 0 0 1 fov 50 aspect 1.3333 }
light { type point color 1 1 1 power 120 p 1 -3 4 }
shader { name checker type diffuse texture "textures/checker.png" }
object {
  shader checker
  type generic-mesh
  name floor
  points 4
    -4 -4 0
     4 -4 0
     4  8 0
    -4  8 0
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs vertex
    0 0
    6 0
    6 9
    0 9
}
