'use strict'
// The WebGL 1.0 API as data: pywebgl/webgl/idl_webgl1.json, generated from the Khronos IDL by
// tools/gen_webgl_idl.py.  A method's position in TABLE.methods is its index on the wire.
// The extensions' API: pywebgl/webgl/extensions/idl_extensions.json (tools/gen_extension_idl.py),
// where an operation's `index` is its extension-method index on the wire.

const path = require('path')
const TABLE = require(path.join(__dirname, '..', '..', 'pywebgl', 'webgl', 'idl_webgl1.json'))
const EXT_TABLE = require(path.join(__dirname, '..', '..', 'pywebgl', 'webgl', 'extensions',
  'idl_extensions.json'))

// name -> [{index, args, returns, ...}, ...] (one entry per overload)
const OVERLOADS = new Map()
TABLE.methods.forEach((m, index) => {
  const entry = Object.assign({ index }, m)
  if (!OVERLOADS.has(m.name)) OVERLOADS.set(m.name, [])
  OVERLOADS.get(m.name).push(entry)
})

module.exports = { TABLE, OVERLOADS, EXT_TABLE }
