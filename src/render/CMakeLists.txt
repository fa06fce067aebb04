# The renderer library arrives with issue 4.
