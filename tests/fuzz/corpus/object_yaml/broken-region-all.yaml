name: tetra
units: m
mesh: tetra.ply
regions: {all: {mesh: tetra.ply}}
