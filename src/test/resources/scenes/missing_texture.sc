% lass test: line 5 names a texture that does not exist.
image { resolution 32 24 aa 0 0 }
camera { type pinhole eye 0 -5 0 target 0 0 0 up 0 0 1 fov 45 aspect 1.3333 }
light { type point color 1 1 1 power 50 p 0 -3 3 }
shader { name s type diffuse texture "no_such_texture.png" }
object { shader s type sphere name ball c 0 0 0 r 1 }
