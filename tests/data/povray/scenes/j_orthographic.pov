// softgl feature scene (orthographic camera, items in any order as POV-Ray 3.5+):
// spotlight, parallel light, checker given as "rgb a rgb b" on a plane at an integer
// height (POV-Ray's 0.001 checker tolerance), interior fade, reflection falloff,
// dispersion.  Reference: POV-Ray 3.7 (tools/povray_references.py).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { orthographic location <0, 4, -10> look_at <0, 0, 0> right x*8 up y*6 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 7, -3> color rgb <0.6,0.5,0.4> spotlight point_at <2,0,0> radius 12 falloff 20 tightness 8 }
light_source { <0, 10, 0> color rgb 0.3 parallel point_at <0.5,0,0.2> }
background { color rgb <0.2, 0.2, 0.3> }
plane { y, -1 pigment { checker rgb 0.8 rgb 0.3 } finish { ambient 0.1 diffuse 0.8 } }
sphere { <-2.5,0,0>, 1 pigment { rgb <0.8,0.3,0.3> } finish { ambient 0.1 diffuse 0.7 phong 0.6 } }
sphere { <0,0,0>, 1 pigment { rgbt <0.3,0.8,0.3,0.6> } interior { ior 1.3 fade_distance 1 fade_power 2 } finish { ambient 0.1 diffuse 0.7 phong 0.6 } }
sphere { <2.5,0,0>, 1 pigment { rgb <0.3,0.3,0.8> } finish { ambient 0.1 diffuse 0.7 phong 0.6 reflection { 0.1, 0.6 falloff 2 } } }
torus { 0.6, 0.2 translate <1.5,-0.8,-2.5> pigment { rgbf <1,1,1,0.9> } interior { ior 1.5 dispersion 1.1 dispersion_samples 7 } finish { ambient 0 diffuse 0.1 } }
