% lass test scene: image, camera and light here; the geometry comes from include_part.sc.
image { resolution 48 36 aa 0 1 filter box }
camera { type pinhole eye 0 -5 1 target 0 0 0 up 0 0 1 fov 45 aspect 1.3333 }
light { type point color 1 1 1 power 100 p 2 -3 3 }
include "include_part.sc"
