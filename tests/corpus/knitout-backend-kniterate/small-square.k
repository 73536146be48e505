;!knitout-2
;;Machine: Kniterate
;;Gauge: 7
;;Carriers: 1 2 3 4 5 6
;;Position: Keep

x-stitch-number 5

in 5

tuck + f1 5
tuck + f3 5
tuck + f5 5
tuck + f7 5
tuck + f9 5
miss + f10 5

in 6

tuck + f1 6
tuck + f3 6
tuck + f5 6
tuck + f7 6
tuck + f9 6
miss + f10 6

tuck - f10 5
tuck - f8 5
tuck - f6 5
tuck - f4 5
tuck - f2 5
miss - f1 5

tuck - f10 6
tuck - f8 6
tuck - f6 6
tuck - f4 6
tuck - f2 6
miss - f1 6

knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5

out 6

;some full-gauge rib for a moment:

rack 0.25
;^ equivalent to `rack 0.5` - using 0.25 so that the knitout live visualizer interprets it correctly (Shima Seiki machines use 0.25 for half-rack)

knit - f10 5
knit - b9 5
knit - f9 5
knit - b8 5
knit - f8 5
knit - b7 5
knit - f7 5
knit - b6 5
knit - f6 5
knit - b5 5
knit - f5 5
knit - b4 5
knit - f4 5
knit - b3 5
knit - f3 5
knit - b2 5
knit - f2 5
knit - b1 5
knit - f1 5

knit + f1 5
knit + b1 5
knit + f2 5
knit + b2 5
knit + f3 5
knit + b3 5
knit + f4 5
knit + b4 5
knit + f5 5
knit + b5 5
knit + f6 5
knit + b6 5
knit + f7 5
knit + b7 5
knit + f8 5
knit + b8 5
knit + f9 5
knit + b9 5
knit + f10 5

knit - f10 5
knit - b9 5
knit - f9 5
knit - b8 5
knit - f8 5
knit - b7 5
knit - f7 5
knit - b6 5
knit - f6 5
knit - b5 5
knit - f5 5
knit - b4 5
knit - f4 5
knit - b3 5
knit - f3 5
knit - b2 5
knit - f2 5
knit - b1 5
knit - f1 5

knit + f1 5
knit + b1 5
knit + f2 5
knit + b2 5
knit + f3 5
knit + b3 5
knit + f4 5
knit + b4 5
knit + f5 5
knit + b5 5
knit + f6 5
knit + b6 5
knit + f7 5
knit + b7 5
knit + f8 5
knit + b8 5
knit + f9 5
knit + b9 5
knit + f10 5

drop b1
drop b2
drop b3
drop b4
drop b5
drop b6
drop b7
drop b8
drop b9

rack 0

;now some seed-like stitching:

xfer f1 b1
xfer f3 b3
xfer f5 b5
xfer f7 b7
xfer f9 b9

knit - f10 5
knit - b9 5
knit - f8 5
knit - b7 5
knit - f6 5
knit - b5 5
knit - f4 5
knit - b3 5
knit - f2 5
knit - b1 5

xfer b1 f1
xfer f2 b2
xfer b3 f3
xfer f4 b4
xfer b5 f5
xfer f6 b6
xfer b7 f7
xfer f8 b8
xfer b9 f9
xfer f10 b10

knit + f1 5
knit + b2 5
knit + f3 5
knit + b4 5
knit + f5 5
knit + b6 5
knit + f7 5
knit + b8 5
knit + f9 5
knit + b10 5

xfer b2 f2
xfer b4 f4
xfer b6 f6
xfer b8 f8
xfer b10 f10

knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5

knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5

knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5

knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5

knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5

knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5

knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5

knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5

knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5

knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5

knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5

knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5

out 5

drop f1
drop f2
drop f3
drop f4
drop f5
drop f6
drop f7
drop f8
drop f9
drop f10
