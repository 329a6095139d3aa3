% lass test scene: flat-shaded triangles and a quad with sharp, contrasting edges.
image { resolution 64 48 aa 0 2 filter box }
background { color 0.05 0.05 0.08 }
camera { type pinhole eye 0 0 5 target 0 0 0 up 0 1 0 fov 50 aspect 1.3333 }
shader { name red type constant color 0.9 0.1 0.1 }
shader { name white type constant color 0.95 0.95 0.95 }
shader { name teal type constant color 0.1 0.6 0.55 }
object {
  shader white
  type generic-mesh
  name quad
  points 4
    -2.0 -1.2 0
     0.4 -1.2 0
     0.4  1.3 0
    -2.0  1.3 0
  triangles 2
    0 1 2
    0 2 3
  normals none
  uvs none
}
object {
  shader red
  type generic-mesh
  name sliver
  points 3
    -1.6 -1.6 0.1
     2.2 -0.3 0.1
    -1.2  0.2 0.1
  triangles 1
    0 1 2
  normals none
  uvs none
}
object {
  shader teal
  type generic-mesh
  name wedge
  points 3
    0.8 1.6 0.2
    2.3 1.5 0.2
    1.1 -1.4 0.2
  triangles 1
    0 1 2
  normals none
  uvs none
}
