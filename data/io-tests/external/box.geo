// A unit box (built-in kernel), coarse, for reader compatibility tests.
lc = 0.6;
Point(1) = {0, 0, 0, lc};
l[] = Extrude {1, 0, 0} { Point{1}; };
s[] = Extrude {0, 1, 0} { Line{l[1]}; };
v[] = Extrude {0, 0, 1} { Surface{s[1]}; };
Physical Volume("body") = {v[1]};
Physical Surface("bottom") = {s[1]};
Physical Line("edge") = {l[1]};
