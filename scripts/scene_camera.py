"""The camera of the doc renders (scripts/render_*.py): one looking at an object's bounding
box from a direction, at a distance that keeps the whole box in a 50 mm lens's view."""
import bpy
from mathutils import Vector


def look_at(scene, obj, direction):
    """Link a camera looking at `obj`'s bounding box along -direction and make it the scene's
    camera; returns the unit direction."""
    corners = [obj.matrix_world @ Vector(c) for c in obj.bound_box]
    centre = sum(corners, Vector()) / 8
    radius = max((c - centre).length for c in corners)
    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    scene.collection.objects.link(camera)
    camera.data.lens = 50
    camera.data.clip_start, camera.data.clip_end = 0.01 * radius, 10 * radius
    d = Vector(direction).normalized()
    camera.location = centre + d * radius * 3.2
    camera.rotation_euler = (-d).to_track_quat('-Z', 'Y').to_euler()
    scene.camera = camera
    return d
