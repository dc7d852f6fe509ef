// Mutation tests (tests/mutation): a layered texture (a striped, partly clear layer over a red
// one) and highlights, modelled without approximation, so that compare counts the beauty image.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.5, 0> }
light_source { <-5, 8, -6> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
plane { y, -0.5 pigment { checker rgb 1, rgb 0.3 } }
sphere { <-1.1, 0.5, 0>, 0.9
  texture { pigment { rgb <0.8, 0.2, 0.1> } finish { phong 0.8 } }
  texture { pigment { gradient y color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbt <1, 1, 1, 1>]
                                             [0.5 rgb <0.1, 0.5, 0.1>] [1 rgb <0.1, 0.5, 0.1>] }
                      scale 0.3 }
            finish { specular 0.5 } } }
sphere { <1.1, 0.5, 0>, 0.9 pigment { rgb <0.9, 0.8, 0.3> } finish { phong 0.9 phong_size 30 metallic } }
