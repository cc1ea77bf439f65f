'use strict'
// Video files decoded by Python (pywebgl/pages/video.py, PyAV: the `video` extra) over the
// bridge (operation -15, pywebgl/bridge/videos.py), for the windows' <video> elements:
//  * videoSupport() -> {ok, reason}: whether Python can decode video, and why not;
//  * openVideo(path) -> {id, width, height, duration, times, alpha}; throws Error(reason);
//  * videoFrame(id, index) -> {width, height, data: Uint8ClampedArray RGBA top-down, straight};
//  * closeVideo(id).

const { getBridge } = require('./bridge')

const OP_VIDEO = -15

function ask (action, argument) {
  const bridge = getBridge()
  bridge.text += `,${OP_VIDEO},${JSON.stringify(action)},${JSON.stringify(argument)}`
  const r = bridge.send(true)
  if (!r) throw new Error(`video ${action}: ${bridge.deathReason}`)
  if (r.r && r.r.error) throw new Error(r.r.error)
  return { reply: r.r, bridge }
}

function videoSupport () {
  try {
    return ask('support', null).reply
  } catch (error) {
    return { ok: false, reason: error.message }
  }
}

function openVideo (file) {
  return ask('open', String(file)).reply
}

function videoFrame (id, index) {
  const { reply, bridge } = ask('frame', [id, index])
  // a copy: the reply's blobs are views of the bridge's read buffer, which the next reply reuses
  return { width: reply.w, height: reply.h, data: new Uint8ClampedArray(bridge.replyBlobs[reply.px]) }
}

function closeVideo (id) {
  try {
    ask('close', id)
  } catch (ignored) {
    // the bridge is gone: so is the decoder
  }
}

module.exports = { videoSupport, openVideo, videoFrame, closeVideo }
