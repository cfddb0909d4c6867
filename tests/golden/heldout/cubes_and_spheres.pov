// Written by hand for hillray's held-out agreement test: the same scene as
// cubes_and_spheres.sdl, in POV-Ray's own terms (object transforms in POV order, finishes
// chosen so POV-Ray's lighting equals Hill's: pigment = diffuse, ambient = Ka*Ig/Kd,
// specular/roughness = Blinn with exponent 1/roughness). Rendered at 320x240.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 max_trace_level 4 adc_bailout 0 }
background { rgb <0.1, 0.1, 0.2> }

#declare ImageWidth = 320;
#declare ImageHeight = 240;
#declare VerticalAngle = 45;
camera {
  perspective
  location <4, 3, 6>
  look_at <0, 0.5, 0>
  sky <0, 1, 0>
  up y
  right -x * ImageWidth / ImageHeight
  angle 2 * degrees(atan(tan(radians(VerticalAngle / 2)) * ImageWidth / ImageHeight))
}

light_source { <5, 8, 4> color rgb <0.8, 0.8, 0.8> }
light_source { <-6, 4, 2> color rgb <0.3, 0.3, 0.4> }

#declare GlobalAmbient = 0.2;

box {
  <-4, -1, -4>, <4, 0, 4>
  pigment { rgb 0.6 }
  finish { ambient rgb 0.2 * GlobalAmbient / 0.6 diffuse 1 specular 0 }
}

sphere {
  <0, 1, 0>, 1
  pigment { rgb <0.8, 0.2, 0.2> }
  finish {
    ambient rgb <0.3 * GlobalAmbient / 0.8, 0.1 * GlobalAmbient / 0.2, 0.1 * GlobalAmbient / 0.2>
    diffuse 1 specular 0.6 roughness 1 / 40
  }
}

box {
  <-1, -1, -1>, <1, 1, 1>
  scale 0.5
  rotate <0, 30, 0>
  translate <-1.8, 0.5, 0.5>
  pigment { rgb <0.2, 0.3, 0.8> }
  finish {
    ambient rgb <0.1 * GlobalAmbient / 0.2, 0.1 * GlobalAmbient / 0.3, 0.3 * GlobalAmbient / 0.8>
    diffuse 1 specular 0.4 roughness 1 / 20
  }
}

sphere {
  <0, 0, 0>, 1
  scale <0.4, 0.35, 0.4>
  translate <1.5, 0.35, 1>
  pigment { rgb <0.7, 0.7, 0.2> }
  finish {
    ambient rgb <0.2 * GlobalAmbient / 0.7, 0.2 * GlobalAmbient / 0.7, 0.1 * GlobalAmbient / 0.2>
    diffuse 1 specular 1 roughness 1 / 100
  }
}

box {
  <-1, -1, -1>, <1, 1, 1>
  scale <0.15, 0.8, 0.15>
  rotate <0, 0, -15>
  translate <0.9, 0.8, -1.6>
  pigment { rgb <0.3, 0.6, 0.3> }
  finish {
    ambient rgb <0.15 * GlobalAmbient / 0.3, 0.2 * GlobalAmbient / 0.6, 0.15 * GlobalAmbient / 0.3>
    diffuse 1 specular 0.2 roughness 1 / 8
  }
}
