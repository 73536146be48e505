;!knitout-2
;;Carriers: 1 2 3 4 5 6 7 8 9 10
x-stitch-number 101
inhook 1
knit - f12 1
knit - f10 1
knit - f8 1
knit - f6 1
knit - f4 1
knit - f2 1
knit + f1 1
knit + f3 1
knit + f5 1
knit + f7 1
knit + f9 1
knit + f11 1
x-stitch-number 102
knit - f12 1
knit - f11 1
knit - f10 1
knit - f9 1
knit - f8 1
knit - f7 1
knit - f6 1
knit - f5 1
knit - f4 1
knit - f3 1
knit - f2 1
knit - f1 1
releasehook 1
knit + f1 1
knit + f2 1
knit + f3 1
knit + f4 1
knit + f5 1
knit + f6 1
knit + f7 1
knit + f8 1
knit + f9 1
knit + f10 1
knit + f11 1
knit + f12 1
knit - f12 1
knit - f11 1
knit - f10 1
knit - f9 1
knit - f8 1
knit - f7 1
knit - f6 1
knit - f5 1
knit - f4 1
knit - f3 1
knit - f2 1
knit - f1 1
xfer f2 b2
xfer f4 b4
xfer f6 b6
xfer f8 b8
xfer f10 b10
xfer f12 b12
knit + f1 1
knit + b2 1
knit + f3 1
knit + b4 1
knit + f5 1
knit + b6 1
knit + f7 1
knit + b8 1
knit + f9 1
knit + b10 1
knit + f11 1
knit + b12 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
knit + f1 1
knit + b2 1
knit + f3 1
knit + b4 1
knit + f5 1
knit + b6 1
knit + f7 1
knit + b8 1
knit + f9 1
knit + b10 1
knit + f11 1
knit + b12 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
knit + f1 1
knit + b2 1
knit + f3 1
knit + b4 1
knit + f5 1
knit + b6 1
knit + f7 1
knit + b8 1
knit + f9 1
knit + b10 1
knit + f11 1
knit + b12 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
knit + f1 1
knit + b2 1
knit + f3 1
knit + b4 1
knit + f5 1
knit + b6 1
knit + f7 1
knit + b8 1
knit + f9 1
knit + b10 1
knit + f11 1
knit + b12 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
knit + f1 1
knit + b2 1
knit + f3 1
knit + b4 1
knit + f5 1
knit + b6 1
knit + f7 1
knit + b8 1
knit + f9 1
knit + b10 1
knit + f11 1
knit + b12 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
xfer b2 f2
xfer b4 f4
xfer b6 f6
xfer b8 f8
xfer b10 f10
xfer b12 f12
outhook 1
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
drop f11
drop f12
