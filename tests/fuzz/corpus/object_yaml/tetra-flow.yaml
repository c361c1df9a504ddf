{name: t, units: m, mesh: tetra.ply, regions: {base: {mesh: tetra.base.ply}}, bump: {center: [0, 0, 0], radius: 1e-3, height: 2e-3, plane_normal: [0, 0, -1]}}
