// Mutation tests (tests/mutation): what the importer mutants change. A translated sphere, a
// difference, an intersection with an inverse sphere and, last, a box, against the background;
// the camera looks at a point in front of them (where import-add-object puts its sphere).
camera { location <0, 2.5, -7> look_at <0, 0.6, -1.5> angle 45 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.1, 0.1, 0.15> }
sphere { 0, 0.7 translate <-1.8, 0.7, 0> pigment { color rgb <0.8, 0.2, 0.2> } }
difference {
  box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> }
  sphere { <0, 1.2, -0.6>, 0.6 }
  pigment { color rgb <0.2, 0.7, 0.3> }
}
intersection {
  sphere { <1.9, 0.7, 0>, 0.8 }
  sphere { <1.9, 0.7, -0.8>, 0.45 inverse }
  pigment { color rgb <0.3, 0.5, 0.9> }
}
box { <-0.4, 1.6, 1>, <0.4, 2.4, 1.8> pigment { color rgb <0.9, 0.8, 0.3> } }
