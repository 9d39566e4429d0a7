// shapes.inc shipped with softgl: basic shapes for softgl's SDL subset.  Finite
// versions stand in for the classic infinite quadrics (which the subset lacks).
// The definitions are softgl's own.
#ifndef (Shapes_Inc_Temp)
#declare Shapes_Inc_Temp = 1;

#declare Sphere = sphere { <0, 0, 0>, 1 }
#declare Ellipsoid = sphere { <0, 0, 0>, 1 }
#declare Cube = box { <-1, -1, -1>, <1, 1, 1> }
#declare UnitBox = box { <-1, -1, -1>, <1, 1, 1> }
#declare Disk_X = cylinder { <-1, 0, 0>, <1, 0, 0>, 1 }
#declare Disk_Y = cylinder { <0, -1, 0>, <0, 1, 0>, 1 }
#declare Disk_Z = cylinder { <0, 0, -1>, <0, 0, 1>, 1 }
#declare Cone_X = cone { <-1, 0, 0>, 1, <1, 0, 0>, 0 }
#declare Cone_Y = cone { <0, -1, 0>, 1, <0, 1, 0>, 0 }
#declare Cone_Z = cone { <0, 0, -1>, 1, <0, 0, 1>, 0 }
#declare Plane_XY = plane { z, 0 }
#declare Plane_XZ = plane { y, 0 }
#declare Plane_YZ = plane { x, 0 }
#declare Ring = difference { cylinder { <0, -0.1, 0>, <0, 0.1, 0>, 1 } cylinder { <0, -0.2, 0>, <0, 0.2, 0>, 0.6 } }
#declare Torus = torus { 1, 0.25 }
#declare Square_X = intersection { plane { y, 1 } plane { -y, 1 } plane { z, 1 } plane { -z, 1 } }
#declare Hexagon = intersection {
  box { <-1, -1, -1>, <1, 1, 1> }
  box { <-1, -1, -1>, <1, 1, 1> rotate <0, 60, 0> }
  box { <-1, -1, -1>, <1, 1, 1> rotate <0, 120, 0> }
  scale <1, 0.25, 1>
}

#end
