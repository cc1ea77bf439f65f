"""Original HTML WebGL pages, unmodified, on pywebgl: ``pywebgl js``, ``pywebgl replay
--pages`` and the frames of ``pywebgl batch PAGE.html``.

The pages run in Node (jsdom) through the page runtime in ``node/lib/page/`` and call WebGL
through the Node package (``node/index.js``, backed by the Python bridge).  This package only
finds Node, hands it the jobs (page, FORMAT.md actions, capture file names) and reads back
what it reports:

* :mod:`pywebgl.pages.node`   -- finding ``node`` and the ``node/`` folder, running the jobs
* :mod:`pywebgl.pages.session` -- one page kept open, driven an action at a time
  (``pywebgl batch PAGE.html``)
* :mod:`pywebgl.pages.cli`    -- ``pywebgl js PAGE.html``
* :mod:`pywebgl.pages.replay` -- a manifest's scenarios on the original lesson pages
* :mod:`pywebgl.pages.decode` -- Pillow image decoding for the runtime's ``<img>``
* :mod:`pywebgl.pages.video`  -- PyAV video decoding for the runtime's ``<video>`` (the
  ``video`` extra; reached over the bridge, ``pywebgl/bridge/videos.py``)
"""
