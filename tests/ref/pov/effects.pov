// The scene of scenes/effects.scene for POV-Ray 3.7, the effects benchmark's twin:
// Blinn-Phong highlights (specular K roughness 1/shininess), two lights with hard
// shadows, a mirror ball and a mirror floor, a glass ball (ior 1.5), a box and a
// small ball; ambient 0.1 of each colour. Linear light (assumed_gamma 1.0), the
// colours given as sRGB values (srgb); right-handed like raystep (right -x·Tx/Ty).
// raystep's 160×120 frame with 2×2 antialiasing casts 320×240 primary rays: this
// scene is rendered at 320×240 without antialiasing (tests/bench.sh), and its
// trace level lets the paths run as deep as raystep's (3 mirror and 4 refracted
// rays a path hold at most: 8 levels with the primary ray).
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light 1 max_trace_level 8 adc_bailout 0 }
camera { perspective location <0, 2, 7> look_at <0, 0.7, 0> right -x*160/120 up y angle 50 }
background { srgb <0.10, 0.10, 0.14> }
light_source { <5, 8, 6> color srgb <1, 1, 1> }
light_source { <-6, 4, 3> color srgb <0.5, 0.4, 0.3> }
plane { y, 0 pigment { srgb <0.7, 0.7, 0.6> }
        finish { ambient 0.1 emission 0 diffuse 1 specular 0 phong 0 reflection 0.2 } }
sphere { <-0.9, 1, 0>, 1 pigment { srgb <0.2, 0.2, 0.2> }
         finish { ambient 0.1 emission 0 diffuse 0.3 specular 0.8 roughness 1/80 phong 0 reflection 0.8 } }
sphere { <1.2, 0.7, 1.2>, 0.7 pigment { srgbt <0, 0, 0, 0.9> }
         finish { ambient 0.1 emission 0 diffuse 0 specular 0.5 roughness 1/100 phong 0 }
         interior { ior 1.5 } }
box { <0.6, 0, -1.6>, <1.8, 1.4, -0.6> pigment { srgb <0.902, 0.624, 0.000> }
      finish { ambient 0.1 emission 0 diffuse 1 specular 0.2 roughness 1/20 phong 0 } }
sphere { <-2.4, 0.4, 1.2>, 0.4 pigment { srgb <0.337, 0.706, 0.914> }
         finish { ambient 0.1 emission 0 diffuse 1 specular 0.5 roughness 1/20 phong 0 } }
