% lass test: line 4 includes a file that does not exist.
image { resolution 32 24 aa 0 0 }
camera { type pinhole eye 0 -5 0 target 0 0 0 up 0 0 1 fov 45 aspect 1.3333 }
include "no_such_part.sc"
