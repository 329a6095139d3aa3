% lass hard scene: a lit sphere behind the camera, which sees nothing (no background either).
image { resolution 48 36 aa 0 2 filter gaussian }
camera { type pinhole eye 0 -5 0 target 0 -10 0 up 0 0 1 fov 45 aspect 1.3333 }
light { type point color 1 1 1 power 100 p 0 -3 3 }
shader { name s type diffuse diff 0.8 0.2 0.2 }
object { shader s type sphere name ball c 0 0 0 r 1 }
