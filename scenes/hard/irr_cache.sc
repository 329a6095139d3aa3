% lass hard scene: Sunflow's irradiance cache, a shading cache filled in render order. With more
% than one thread the cache, and with it the image, depends on which bucket finishes first; on one
% thread it is reproducible. (Sunflow's bucket sampler passes no per-sample shading cache; this is
% the global-illumination engine's own cache.)
image { resolution 48 36 aa 0 2 filter gaussian }
trace-depths { diff 1 refl 2 refr 2 }
gi { type irr-cache samples 32 tolerance 0.05 spacing 0.05 5.0 }
background { color 0.6 0.65 0.7 }
camera { type pinhole eye 0 -5 1 target 0 0 0.5 up 0 0 1 fov 45 aspect 1.3333 }
light { type point color 1 1 1 power 150 p 1 -3 4 }
shader { name red type diffuse diff 0.8 0.2 0.15 }
shader { name floor type diffuse diff 0.6 0.6 0.55 }
object { shader red type sphere name ball c -0.3 0 0.6 r 0.6 }
object { shader floor type plane name ground p 0 0 0 n 0 0 1 }
