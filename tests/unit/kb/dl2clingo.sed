# Test helper only: a mechanical DLV -> clingo translation of the constructs kb/handbook.dl uses,
# for solving the handbook with the clingo binary while our own emitter cannot yet.
s/ v / | /g
s/#maxint *= *\([0-9][0-9]*\) *\./#const maxint=\1./
s/#int(\([A-Z][A-Za-z0-9_]*\))/\1=0..maxint/g
# DLV's integers are 0..#maxint: `V = A + B` is false above #maxint (issue 7).
s/\([A-Z][A-Za-z0-9_]*\) = \([A-Z0-9][A-Za-z0-9_]*\) + \([A-Z0-9][A-Za-z0-9_]*\)\./\1 = \2 + \3, \1 <= maxint./
