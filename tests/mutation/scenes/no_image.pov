// Mutation tests (tests/mutation): a torus that POV-Ray does not draw (no_image). zeroset's import
// does not model no_image today and draws it: compare must fail.
camera { location <0, 2.5, -6> look_at 0 angle 45 }
light_source { <-5, 8, -6> color rgb 1 }
sphere { <0, 0.6, 0>, 0.6 pigment { color rgb <0.8, 0.2, 0.2> } }
torus { 1.4, 0.25 no_image pigment { color rgb <0.3, 0.7, 0.9> } }
