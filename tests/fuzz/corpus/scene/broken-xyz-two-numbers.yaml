robot: {hand: h.urdf, base: {xyz: [0, 0]}}
object: {mesh: m.ply}
controller: {name: active}
duration_s: 1
