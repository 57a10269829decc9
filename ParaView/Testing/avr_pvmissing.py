# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""A pvserver without the plugin, a pvpython client with it: "Adaptive Volume" is not offered
(ParaView lists the server's representations) and asking for it leaves the data shown as it
was, with no crash on either side. Run as: pvpython avr_pvmissing.py PLUGIN PORT"""
import sys

from paraview.simple import Connect, GetActiveViewOrCreate, LoadPlugin, Render, Show, Wavelet

plugin, port = sys.argv[1], int(sys.argv[2])
Connect("localhost", port)
LoadPlugin(plugin, remote=False, ns=globals())
view = GetActiveViewOrCreate("RenderView")
display = Show(Wavelet(), view)
before = display.Representation
offered = "Adaptive Volume" in display.Representation.Available
display.SetRepresentationType("Adaptive Volume")
Render(view)
print("plugin on the client only: offered %s; shown as %r, was %r" % (
    offered, display.Representation, before))
# An exception, not sys.exit (see avr_pvchecks.py).
if offered or display.Representation != before:
    raise RuntimeError("a representation the server lacks was offered or taken")
