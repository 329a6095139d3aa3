% lass test scene part, included by include_main.sc: two spheres on a floor.
shader { name orange type diffuse diff 0.9 0.45 0.1 }
shader { name gray type diffuse diff 0.5 0.5 0.5 }
object { shader gray type plane p 0 0 -1 n 0 0 1 }
object { shader orange type sphere name left c -0.8 0 0 r 0.7 }
object { shader orange type sphere name right c 0.9 0.3 -0.3 r 0.5 }
