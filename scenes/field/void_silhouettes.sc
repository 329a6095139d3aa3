% lass field scene: objects in a void. Written for lass (scenes/field/README.md). Z is up. A
% teapot, a torus, a few balls and a tumbling box float in empty space: no floor, no sky, no
% background shader, so a camera ray that misses them hits nothing (black, alpha 0) and every
% silhouette pixel is partly covered. Lit only by one small square area light above and to the
% left of the camera (samples 16, so 32 shadow rays per point: Sunflow samples each triangle);
% the far sides fall to black against the black void. Phong, Ward and shiny shaders beside
% diffuse ones; the glossy ones reflect each other and the void. Gaussian filter.

image {
  resolution 640 360
  aa 0 2
  filter gaussian
}

trace-depths {
  diff 1
  refl 2
  refr 0
}

camera {
  type pinhole
  eye 0.8 -7 1.6
  target 0 0 0.4
  up 0 0 1
  fov 45
  aspect 1.7778
}

% A 0.4 x 0.4 square facing the objects (its normal points to +x and +y, at the objects).
light {
  type meshlight
  name panel
  emit 1 0.95 0.88
  radiance 320
  samples 16
  points 4
    -3.6 -3.4 4.2
    -3.3 -3.7 4.2
    -3.3 -3.7 3.8
    -3.6 -3.4 3.8
  triangles 2
    0 1 2
    0 2 3
}

shader { name teapot_phong type phong diff 0.5 0.1 0.06 spec 0.9 0.9 0.9 120 samples 4 }
shader { name torus_matte type diffuse diff 0.7 0.68 0.6 }
shader { name ball_ward type ward diff 0.05 0.12 0.3 spec 0.6 0.6 0.6 rough 0.08 0.08 samples 4 }
shader { name ball_chrome type shiny diff 0.1 0.1 0.1 refl 0.8 }
shader { name ball_matte type diffuse diff 0.3 0.55 0.25 }
shader { name box_matte type diffuse diff 0.85 0.62 0.2 }

object {
  shader teapot_phong
  transform { scaleu 0.009 rotatez -20 rotatex 10 translate -0.2 0.4 -0.2 }
  type teapot
  name teapot
  subdivs 6
  smooth true
}

% The torus: tube radius 0.12, ring radius 0.55, tilted on two axes.
object {
  shader torus_matte
  transform { rotatex 70 rotatez 35 translate 1.85 0.8 1.05 }
  type torus
  name ring
  r 0.12 0.55
}

object { shader ball_ward type sphere name ball_blue c -1.85 0.6 1.0 r 0.5 }
object { shader ball_chrome type sphere name chrome_ball c 1.0 -1.4 -0.35 r 0.35 }
object { shader ball_matte type sphere name ball_small1 c -1.0 -1.2 1.3 r 0.16 }
object { shader ball_matte type sphere name ball_small2 c 0.7 -0.8 1.5 r 0.1 }
object { shader ball_ward type sphere name ball_small3 c -1.7 -1.0 -0.45 r 0.22 }

object {
  noinstance
  type generic-mesh
  name unit_box
  points 8
    -1 -1 -1   1 -1 -1   1 1 -1   -1 1 -1
    -1 -1  1   1 -1  1   1 1  1   -1 1  1
  triangles 12
    0 2 1  0 3 2   4 5 6  4 6 7
    0 1 5  0 5 4   1 2 6  1 6 5
    2 3 7  2 7 6   3 0 4  3 4 7
  normals none
  uvs none
}
instance { name tumbling_box geometry unit_box transform { scaleu 0.3 rotatex 30 rotatey 40 rotatez 15 translate 2.05 -0.3 -0.45 } shader box_matte }
