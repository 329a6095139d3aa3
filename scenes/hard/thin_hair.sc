% lass hard scene: geometry thinner than a subpixel. At 48x36 and aa 0 2 a subpixel is about
% 0.02 scene units wide here; the hair strands are 0.004 wide and the cylinders 0.006 thick, so
% most grid points miss them and refinement finds them only by luck (or by the object-space features).
image { resolution 48 36 aa 0 2 filter gaussian }
background { color 0.02 0.02 0.03 }
camera { type pinhole eye 0 -5 0 target 0 0 0 up 0 0 1 fov 45 aspect 1.3333 }
light { type point color 1 1 1 power 150 p -1 -4 3 }
shader { name pale type diffuse diff 0.9 0.85 0.7 }
shader { name bright type constant color 1 1 1 }
shader { name rod type diffuse diff 0.3 0.7 0.9 }
object {
  shader pale
  type hair
  name strands
  segments 3
  width 0.004
  points 48
    -1.6 0 -1.2   -1.4 0 -0.4   -1.5 0 0.4   -1.3 0 1.2
    -1.0 0 -1.2   -0.7 0 -0.4   -0.9 0 0.4   -0.6 0 1.2
    -0.4 0 -1.2   -0.1 0 -0.4   -0.3 0 0.4    0.0 0 1.2
     0.2 0 -1.2    0.5 0 -0.4    0.3 0 0.4    0.6 0 1.2
}
object {
  shader bright
  type hair
  name glints
  segments 1
  width 0.003
  points 18
    -2.0 0.5 -1.0   2.0 0.5 1.0
    -2.0 0.5  0.0   2.0 0.5 -0.6
    -2.0 0.5  1.3   2.0 0.5 -1.4
}
object {
  shader rod
  transform { scale 0.006 0.006 1.4 rotatey 12 translate 1.1 0 0 }
  type cylinder
  name rod_a
}
object {
  shader rod
  transform { scale 0.003 0.003 1.4 rotatey -30 translate 1.5 0 0 }
  type cylinder
  name rod_b
}
