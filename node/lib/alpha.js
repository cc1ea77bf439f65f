'use strict'
// Premultiplying RGBA bytes by their alpha and undoing it, in place (rounded to nearest, as
// Skia's 8-bit conversions do): what an ImageBitmap made with premultiplyAlpha "premultiply"
// (or "default") holds, and what drawing one onto a straight-alpha 2D canvas undoes.

function premultiply (data) {
  for (let i = 0; i < data.length; i += 4) {
    const a = data[i + 3]
    if (a === 255) continue
    data[i] = Math.round(data[i] * a / 255)
    data[i + 1] = Math.round(data[i + 1] * a / 255)
    data[i + 2] = Math.round(data[i + 2] * a / 255)
  }
  return data
}

// A fully transparent pixel has no colour left to recover: (0, 0, 0, 0).
function unpremultiply (data) {
  for (let i = 0; i < data.length; i += 4) {
    const a = data[i + 3]
    if (a === 255) continue
    if (a === 0) {
      data[i] = data[i + 1] = data[i + 2] = 0
      continue
    }
    data[i] = Math.min(255, Math.round(data[i] * 255 / a))
    data[i + 1] = Math.min(255, Math.round(data[i + 1] * 255 / a))
    data[i + 2] = Math.min(255, Math.round(data[i + 2] * 255 / a))
  }
  return data
}

module.exports = { premultiply, unpremultiply }
