// max and min where an operand is undefined: POV-Ray 3.7 and zeroset side by side.
// Left: max(y, sqrt(x) - 0.5), defined everywhere (max(a, NaN) = a): the solid is y < 0, x < 0.25.
// Right: max(sqrt(x) - 0.5, y), undefined for x < 0 (max(NaN, a) = NaN).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.2, -4.5> look_at <0, -0.2, 0> angle 50 }
light_source { <-3, 6, -5> rgb 1 }
background { rgb <0.2, 0.25, 0.3> }
#declare Box = box { <-1, -1, -1>, <1, 1, 1> }
isosurface {
    function { max(y, sqrt(x) - 0.5) }
    contained_by { box { <-1, -1, -1>, <1, 1, 1> } }
    max_gradient 4
    pigment { rgb <0.9, 0.6, 0.2> }
    translate <-1.2, 0, 0>
}
isosurface {
    function { max(sqrt(x) - 0.5, y) }
    contained_by { box { <-1, -1, -1>, <1, 1, 1> } }
    max_gradient 4
    pigment { rgb <0.3, 0.6, 0.9> }
    translate <1.2, 0, 0>
}
