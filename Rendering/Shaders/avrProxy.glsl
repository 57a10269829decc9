// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The vertex shader's part: VTK's box, moved so that every ray the CPU path integrates gets a
// fragment (avr::ShaderProxy says how far, and why). avrMakeRay clips each ray to the true box.
uniform vec3 avr_proxyCenter; // the box's centre, data coordinates
uniform vec3 avr_proxyPush;   // how far its faces move out, per axis
// A camera inside the volume: the plane of VTK's cap, dot(avr_capNormal, x) = avr_capPlane.x,
// with its vertices within avr_capPlane.y of it (negative: no cap), and how far about which
// centre it grows.
uniform vec3 avr_capNormal;
uniform vec2 avr_capPlane;
uniform vec3 avr_capCenter;
uniform float avr_capScale;

vec3 avrProxyVertex(vec3 p)
{
  if (abs(dot(avr_capNormal, p) - avr_capPlane.x) <= avr_capPlane.y)
  {
    return avr_capCenter + avr_capScale * (p - avr_capCenter);
  }
  return p + avr_proxyPush * sign(p - avr_proxyCenter);
}
