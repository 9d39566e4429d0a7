// textures.inc shipped with softgl: a basic set of the classic texture names,
// written for softgl's SDL subset (solid colours, checker, gradient, wood,
// standard finishes).  The definitions are softgl's own.
#ifndef (Textures_Inc_Temp)
#declare Textures_Inc_Temp = 1;

#ifndef (Colors_Inc_Temp)
#include "colors.inc"
#end

// ---- finishes
#declare Dull = finish { specular 0.5 roughness 0.15 }
#declare Shiny = finish { specular 1 roughness 0.001 }
#declare Glossy = finish { specular 1 roughness 0.0001 }
#declare Phong_Dull = finish { phong 0.5 phong_size 1 }
#declare Phong_Shiny = finish { phong 1 phong_size 200 }
#declare Phong_Glossy = finish { phong 1 phong_size 300 }
#declare Luminous = finish { ambient 1 diffuse 0 }
#declare Mirror = finish { ambient 0 diffuse 0 reflection 1 }
#declare Metal = finish { metallic ambient 0.2 diffuse 0.7 brilliance 6 reflection 0.25 phong 0.75 phong_size 80 }
#declare Glass_Finish = finish { ambient 0 diffuse 0 reflection 0.1 phong 0.3 phong_size 90 }

// ---- interiors
#declare I_Glass = interior { ior 1.5 }
#declare I_Water = interior { ior 1.33 }
#declare I_Diamond = interior { ior 2.42 dispersion 1.02 }

// ---- glass
#declare Glass = texture { pigment { color rgbf <1, 1, 1, 0.7> } finish { Glass_Finish } }
#declare Glass2 = texture { pigment { color rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 reflection 0.5 phong 0.3 phong_size 60 } }
#declare Glass3 = texture { pigment { color rgbf <0.98, 0.98, 0.98, 0.9> } finish { ambient 0.1 diffuse 0.1 reflection 0.1 specular 0.8 roughness 0.003 } }
#declare Green_Glass = texture { pigment { color rgbf <0.8, 1, 0.95, 0.9> } finish { Glass_Finish } }
#declare M_Glass = material { texture { Glass } interior { I_Glass } }

// ---- metals
#declare Chrome_Texture = texture { pigment { color rgb <0.658824, 0.658824, 0.658824> } finish { ambient 0.3 diffuse 0.7 reflection 0.15 brilliance 8 specular 0.8 roughness 0.1 } }
#declare Polished_Chrome = texture { pigment { color rgb <0.2, 0.2, 0.2> } finish { ambient 0.1 diffuse 0.7 brilliance 6 reflection 0.6 phong 0.8 phong_size 120 } }
#declare Brass_Texture = texture { pigment { color Brass } finish { Metal } }
#declare Gold_Texture = texture { pigment { color BrightGold } finish { Metal } }
#declare Silver_Texture = texture { pigment { color Silver } finish { Metal } }
#declare Copper_Texture = texture { pigment { color Copper } finish { Metal } }
#declare Bronze_Texture = texture { pigment { color Bronze } finish { Metal } }

// ---- woods (the wood pattern: rings around the z axis)
#declare Cherry_Wood = pigment { wood color_map { [0.0 color rgb <0.666, 0.312, 0.2>] [0.8 color rgb <0.666, 0.312, 0.2>] [1.0 color rgb <0.4, 0.133, 0.066>] } }
#declare Pine_Wood = pigment { wood color_map { [0.0 color rgb <1, 0.85, 0.5>] [0.8 color rgb <1, 0.85, 0.5>] [1.0 color rgb <0.6, 0.45, 0.25>] } }
#declare Dark_Wood = pigment { wood color_map { [0.0 color rgb <0.43, 0.26, 0.1>] [0.9 color rgb <0.43, 0.26, 0.1>] [1.0 color rgb <0.25, 0.12, 0.04>] } }
#declare Tan_Wood = pigment { wood color_map { [0.0 color rgb <0.89, 0.6, 0.3>] [0.6 color rgb <0.89, 0.6, 0.3>] [1.0 color rgb <0.6, 0.4, 0.2>] } }
#declare White_Wood = pigment { wood color_map { [0.0 color rgb <0.93, 0.71, 0.53>] [0.9 color rgb <0.93, 0.71, 0.53>] [1.0 color rgb <0.6, 0.33, 0.27>] } }

// ---- simple patterned textures
#declare Blue_Sky = pigment { gradient y color_map { [0.0 color rgb <0.6, 0.7, 1.0>] [1.0 color rgb <0.1, 0.2, 0.8>] } }
#declare Jade = texture { pigment { color rgb <0.3, 0.7, 0.4> } finish { phong 0.6 phong_size 60 } }

#end
