// The scene of scenes/lambert.scene for POV-Ray 3.7, to check raystep's Lambert shading.
// Linear light (assumed_gamma 1.0), colours given as sRGB values (srgb), no ambient,
// diffuse 1, no highlight; right-handed like raystep (right -x·Tx/Ty).
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light 0 }
camera { perspective location <0, 2, 7> look_at <0, 0.7, 0> right -x*160/120 up y angle 50 }
background { srgb <0.1, 0.1, 0.15> }
#declare F = finish { ambient 0 emission 0 diffuse 1 specular 0 phong 0 }
light_source { <5, 8, 6> color srgb <1, 1, 1> }
light_source { <-6, 4, 3> color srgb <0.5, 0.4, 0.3> }
plane { y, 0 pigment { srgb <0.7, 0.7, 0.6> } finish { F } }
sphere { <0, 1, 0>, 1 pigment { srgb <0.9, 0.35, 0.2> } finish { F } }
sphere { <1.8, 0.6, 0.8>, 0.6 pigment { srgb <0.3, 0.6, 0.9> } finish { F } }
box { <-2.6, 0, -0.8>, <-1.4, 1.2, 0.4> pigment { srgb <0.3, 0.8, 0.4> } finish { F } }
