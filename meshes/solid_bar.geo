// Gmsh source of meshes/solid_bar.msh: the solid cantilever's base hexahedral mesh
// (refinement 0 of fem/solid/solid_geometry.h), 304.8 x 38.1 x 4.45 mm, x along the beam from
// the clamped root, y across, z up, neutral axis at z = 0 (SI units, metres).
// The committed .msh was written by scripts/write_solid_mesh.py (same nodes, same element
// order) because gmsh is not installed where it was made; `gmsh -3 -format msh22
// solid_bar.geo` meshes the same structured grid, possibly with another numbering.
// Physical tags: surface 1 = clamped root face, surface 2 = cavity footprint on the top face
// (boundary ids in deal.II), volume 1 = the bar.
L = 0.3048; B = 0.0381; H = 4.45e-3;
// Footprint: cavity inside 6.68 x 9.45 mm, walls 1.6 mm, centre 5 mm from the free end; its
// end wall is flush with the free end (solid_geometry.h).
XF = L - 5.0e-3 - 0.5 * 6.68e-3 - 1.6e-3;
YF = 0.5 * 9.45e-3 + 1.6e-3;
NROOT = 16; // ceil(XF / (B / 2)) elements along the root part

Point(1) = {0, -B/2, -H/2}; Point(2) = {XF, -B/2, -H/2}; Point(3) = {L, -B/2, -H/2};
Point(4) = {0, -YF, -H/2};  Point(5) = {XF, -YF, -H/2};  Point(6) = {L, -YF, -H/2};
Point(7) = {0, YF, -H/2};   Point(8) = {XF, YF, -H/2};   Point(9) = {L, YF, -H/2};
Point(10) = {0, B/2, -H/2}; Point(11) = {XF, B/2, -H/2}; Point(12) = {L, B/2, -H/2};

// Lines along x (root part and footprint part) on the four y levels.
Line(1) = {1, 2};   Line(2) = {2, 3};
Line(3) = {4, 5};   Line(4) = {5, 6};
Line(5) = {7, 8};   Line(6) = {8, 9};
Line(7) = {10, 11}; Line(8) = {11, 12};
// Lines along y on the three x levels.
Line(9) = {1, 4};   Line(10) = {4, 7};  Line(11) = {7, 10};
Line(12) = {2, 5};  Line(13) = {5, 8};  Line(14) = {8, 11};
Line(15) = {3, 6};  Line(16) = {6, 9};  Line(17) = {9, 12};

Transfinite Line{1, 3, 5, 7} = NROOT + 1;
Transfinite Line{2, 4, 6, 8} = 2;
Transfinite Line{9:17} = 2;

// Six rectangles of the bottom face: root part (a) and footprint part (b) of the three strips.
Curve Loop(1) = {1, 12, -3, -9};  Plane Surface(1) = {1};
Curve Loop(2) = {2, 15, -4, -12}; Plane Surface(2) = {2};
Curve Loop(3) = {3, 13, -5, -10}; Plane Surface(3) = {3};
Curve Loop(4) = {4, 16, -6, -13}; Plane Surface(4) = {4};
Curve Loop(5) = {5, 14, -7, -11}; Plane Surface(5) = {5};
Curve Loop(6) = {6, 17, -8, -14}; Plane Surface(6) = {6};
Transfinite Surface{1:6};
Recombine Surface{1:6};

// One element through the thickness. Extrude returns {top, volume, sides...} per surface;
// the side at index 5 of an extruded surface comes from its fourth curve (the x = 0 edge for
// the root-part rectangles 1, 3, 5).
s1[] = Extrude {0, 0, H} { Surface{1}; Layers{1}; Recombine; };
s2[] = Extrude {0, 0, H} { Surface{2}; Layers{1}; Recombine; };
s3[] = Extrude {0, 0, H} { Surface{3}; Layers{1}; Recombine; };
s4[] = Extrude {0, 0, H} { Surface{4}; Layers{1}; Recombine; };
s5[] = Extrude {0, 0, H} { Surface{5}; Layers{1}; Recombine; };
s6[] = Extrude {0, 0, H} { Surface{6}; Layers{1}; Recombine; };

Physical Surface("root", 1) = {s1[5], s3[5], s5[5]};
Physical Surface("cavity_footprint", 2) = {s4[0]};
Physical Volume("bar", 1) = {s1[1], s2[1], s3[1], s4[1], s5[1], s6[1]};
Coherence;
