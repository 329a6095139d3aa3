% lass hard scene: nothing but a camera and the background; every ray misses.
image { resolution 48 36 aa 0 2 filter gaussian }
background { color 0.3 0.4 0.5 }
camera { type pinhole eye 0 -5 0 target 0 0 0 up 0 0 1 fov 45 aspect 1.3333 }
