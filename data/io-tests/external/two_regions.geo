// Two unit boxes side by side: two volumes, two physical regions ("liver" 1, "vessel" 2) and
// a physical surface, so that files carry physical and elementary tags that differ.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMin = 0.7;
Mesh.MeshSizeMax = 0.7;
Box(1) = {0, 0, 0, 1, 1, 1};
Box(2) = {1, 0, 0, 1, 1, 1};
Coherence;
Physical Volume("liver", 5) = {1};
Physical Volume("vessel", 7) = {2};
Physical Surface("skin", 3) = {1};
