# A field brought as a GIS polygon: the coverage runs in the local east-north frame about the
# field's centre, and geo.geojson holds the run mapped back to WGS84 (open it in QGIS or any GIS
# tool: the field, each drone's trajectory, its final position and its final cell).
#   voroswarm run examples/geodata/field_from_geojson.yaml --out field
name: field from a GeoJSON polygon
duration: 120
domain: {geojson: al_mirfa_field.geojson}
density:
  uniform: 0.2
  gaussians: [{mean: [300, 200], sigma: 150, weight: 1}]   # east and north of the field's centre [m]
sensing: {range: 250}
team: {count: 8, spawn: {radius: 60, min_separation: 2}}
controller: {law: smooth, max_speed: 8}
radio: {range: 600}
noise: {position: 1}
