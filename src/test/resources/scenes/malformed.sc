% lass test: a syntax error on line 6 (the object block lacks its closing brace before "light").
image { resolution 32 24 aa 0 0 }
camera { type pinhole eye 0 -5 0 target 0 0 0 up 0 0 1 fov 45 aspect 1.3333 }
shader { name s type diffuse diff 0.5 0.5 0.5 }
object { shader s type sphere name ball c 0 0 0 r 1
light { type point color 1 1 1 power 50 p 0 -3 3 }
