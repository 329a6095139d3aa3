% lass hard scene: high dynamic range. A visible emitter (a sphere with a constant shader of
% radiance 50) and a small bright mesh light sit beside an almost black wall and floor, so every
% edge of the emitters jumps from near 0 to far above the displayable range. Jittered samples.
image { resolution 48 36 aa 0 2 filter gaussian jitter true }
trace-depths { diff 1 refl 2 refr 2 }
background { color 0 0 0 }
camera { type pinhole eye 0 -5 0.8 target 0 0 0.5 up 0 0 1 fov 45 aspect 1.3333 }
shader { name sun type constant color 50 50 50 }
shader { name soot type diffuse diff 0.03 0.03 0.03 }
shader { name chrome type mirror refl 0.9 0.9 0.9 }
light {
  type meshlight
  name panel
  emit 1 0.9 0.8
  radiance 40
  samples 4
  points 4
    0.8 0.5 1.6
    1.6 0.5 1.6
    1.6 0.5 2.0
    0.8 0.5 2.0
  triangles 2
    0 1 2
    0 2 3
}
object { shader sun type sphere name emitter c -0.9 0.5 0.9 r 0.35 }
object { shader chrome type sphere name ball c 0.6 0 0.35 r 0.35 }
object { shader soot type plane name floor p 0 0 0 n 0 0 1 }
object { shader soot type plane name wall p 0 1.5 0 n 0 -1 0 }
