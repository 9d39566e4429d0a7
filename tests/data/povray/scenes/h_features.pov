// softgl feature scene: CSG (difference, intersection, merge), torus, disc,
// smooth triangles, mesh2, spotlight and parallel light, gradient pigment,
// metallic, brilliance, specular, #declare/#while/#if and an include file.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 max_trace_level 5 }
camera { location <0, 3, -8> right x*4/3 up y angle 55 look_at <0, 0.5, 0> }
light_source { <-5, 8, -6> color rgb 0.8 }
light_source { <4, 6, -3> color rgb <0.6, 0.5, 0.4> spotlight point_at <1, 0, 0> radius 15 falloff 25 tightness 5 }
light_source { <0, 10, 0> color rgb 0.2 parallel point_at <0, 0, 0> }
background { color rgb <0.1, 0.12, 0.18> }
plane { y, -1 pigment { gradient x color_map { [0 color rgb <0.9, 0.9, 0.8>] [0.5 color rgb <0.5, 0.4, 0.3>] [1 color rgb <0.9, 0.9, 0.8>] } scale 1.5 } finish { ambient 0.1 diffuse 0.8 } }
#declare Cut = difference {
  box { <-1, -1, -1>, <1, 1, 1> }
  sphere { <0, 0, 0>, 1.3 }
  pigment { color Orange } finish { ambient 0.1 diffuse 0.7 specular 0.4 roughness 0.03 }
}
object { Cut scale 0.6 rotate <0, 30, 0> translate <-2.6, -0.4, 1> }
intersection {
  sphere { <0, 0, 0>, 1 }
  cylinder { <0, -2, 0>, <0, 2, 0>, 0.6 }
  pigment { color rgb <0.2, 0.6, 0.9> } finish { ambient 0.1 diffuse 0.6 brilliance 3 phong 0.7 phong_size 50 }
  translate <-0.9, 0, 2.5>
}
merge {
  sphere { <-0.35, 0, 0>, 0.5 }
  sphere { <0.35, 0, 0>, 0.5 }
  pigment { color rgbf <0.9, 1, 0.9, 0.7> } interior { ior 1.3 }
  finish { ambient 0 diffuse 0.2 phong 0.8 phong_size 80 }
  translate <1.2, -0.45, -1.5>
}
torus { 0.8, 0.25 rotate <70, 0, 0> translate <1.2, 0.3, 1.8>
  pigment { color Gold } finish { ambient 0.1 diffuse 0.5 metallic reflection 0.3 specular 0.8 roughness 0.01 } }
disc { <2.9, -0.99, -0.5>, y, 0.8, 0.3 pigment { color Red } finish { ambient 0.2 diffuse 0.7 } }
smooth_triangle { <-3, -1, -1>, <0, 1, -0.3>, <-1.6, 1.2, -0.2>, <0.3, 1, 0>, <-2.2, -1, -1.9>, <-0.3, 1, 0>
  pigment { color rgb <0.8, 0.3, 0.8> } finish { ambient 0.1 diffuse 0.7 phong 0.5 } }
mesh2 {
  vertex_vectors { 4, <0, 0, 0>, <1, 0, 0>, <1, 1, 0>, <0, 1, 0> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  pigment { checker color White color rgb <0.2, 0.3, 0.5> scale 0.25 }
  finish { ambient 0.2 diffuse 0.7 }
  rotate <0, -20, 0> translate <2.2, -0.2, 3>
}
#declare I = 0;
#while (I < 5)
  sphere { <-0.6 + I * 0.3, -0.85, -2.6>, 0.14
    #if (mod(I, 2) = 0) pigment { color rgb <1, 0.9, 0.2> } #else pigment { color rgb <0.2, 0.9, 0.4> } #end
    finish { ambient 0.1 diffuse 0.7 phong 0.5 } }
  #declare I = I + 1;
#end
cone { <0, -1, 0>, 0.5, <0, 0.4, 0>, 0.1 open pigment { color rgb <0.9, 0.5, 0.5> } finish { ambient 0.2 diffuse 0.6 } translate <0.3, 0, 0.2> }
