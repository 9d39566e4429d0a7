// softgl feature scene (perspective): standard includes, #local, rand/seed and the float/vector
// functions, direction/sky, light fade_distance/fade_power, a shadowless light (no
// highlights), wood (triangle wave), PNG and JPEG image_map, rgbft, interior fade,
// metallic reflection and highlights, mesh with smooth triangles, inverse, no_shadow,
// matrix and transform, shapes.inc objects.  Reference: POV-Ray 3.7 (tools/povray_references.py).
#version 3.7;
#include "colors.inc"
#include "textures.inc"
#include "shapes.inc"
global_settings { assumed_gamma 1.0 max_trace_level 6 adc_bailout 0.01 ambient_light rgb <0.8,0.9,1> }
#declare S = seed(42);
#local R = rand(S);
camera { location <0, 3, -9> direction <0,0,1.5> sky <0.05,1,0> right x*4/3 up y look_at <0, 0.3, 0> }
light_source { <-5, 8, -6> color rgb 1 fade_distance 6 fade_power 2 }
light_source { <5, 6, -5> color rgb 0.4 shadowless }
background { color rgb <0.1, 0.12, 0.18> }
plane { y, -1 pigment { wood color_map { [0 rgb <0.6,0.4,0.2>] [1 rgb <0.3,0.15,0.05>] } scale 0.3 rotate <0,0,0> } finish { ambient 0.1 diffuse 0.8 } }
box { <-1,-1,-1>, <1,1,1> scale 0.7 rotate <0, 20+R*0, 0> translate <-2.5, -0.3, 1> pigment { image_map { png "i_tex.png" } translate <-0.5,-0.5,0> scale 1.4 } finish { ambient 0.2 diffuse 0.7 } }
box { <-0.6,-0.6,-0.6>, <0.6,0.6,0.6> translate <-0.6, -0.4, 2> pigment { image_map { jpeg "i_tex.jpg" interpolate 2 } translate <-0.5,-0.5,0> scale 1.2 } finish { ambient 0.2 diffuse 0.7 } }
sphere { <0,0,0>, 0.8 translate <1.2, -0.2, 0.5> pigment { color rgbft <1, 0.8, 0.8, 0.3, 0.3> } finish { ambient 0.05 diffuse 0.3 phong 0.9 phong_size 60 reflection { 0.2 metallic } } interior { ior 1.4 fade_distance 0.5 fade_power 1 } }
sphere { <2.9, 0.2, 2>, 0.9 pigment { rgb <0.8,0.7,0.2> } finish { ambient 0.1 diffuse 0.4 specular 0.9 roughness 0.02 metallic reflection 0.5 } }
mesh { triangle { <-3,-1,3>, <-1,-1,3.5>, <-2,1,3.5> } smooth_triangle { <-1,-1,3.5>, <0,0,-1>, <0.5,-1,3.5>, <0,0.2,-1>, <-0.2,1,3.6>, <0.2,0,-1> } pigment { rgb <0.3,0.8,0.5> } finish { ambient 0.1 diffuse 0.7 phong 0.4 } }
difference { sphere { 0, 0.6 } sphere { <0.3,0.3,-0.3>, 0.4 inverse } pigment { gradient <0,2,0> color_map { [0 rgb <0.9,0.3,0.3>] [1 rgb <0.3,0.3,0.9>] } scale 0.5 } translate <0.2,-0.4,-1.8> no_shadow }
object { Cube scale 0.3 matrix <1,0,0, 0.3,1,0, 0,0,1, 0,0,0> transform { rotate y*15 translate <2.2,-0.7,-1.5> } pigment { rgb vnormalize(<1,1,0>) * min(1, max(0.3, abs(sin(pi/4)))) } }
#declare K = 0;
#while (K < 4)
  #if (mod(K,2) = 1) sphere { <-1.5 + K*0.5 + vlength(<0,0,0>), -0.85, -2.8 + 0*vdot(x,y)>, 0.15 pigment { rgb <int(2.7)/2, pow(0.5,2), sqrt(0.25)> } }
  #else cylinder { <-1.5 + K*0.5, -1, -2.8>, <-1.5 + K*0.5, -0.6, -2.8> + vcross(x,y)*0, 0.1 pigment { rgb cos(0)*<0.2,0.4,1> } } #end
  #declare K = K + 1;
#end
