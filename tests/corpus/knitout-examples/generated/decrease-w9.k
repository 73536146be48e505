;!knitout-2
;;Carriers: 1 2 3 4 5 6 7 8 9 10
inhook 3
tuck - f9 3
tuck - f7 3
tuck - f5 3
tuck - f3 3
tuck - f1 3
tuck + f2 3
tuck + f4 3
tuck + f6 3
tuck + f8 3
knit - f9 3
knit - f8 3
knit - f7 3
knit - f6 3
knit - f5 3
knit - f4 3
knit - f3 3
knit - f2 3
knit - f1 3
knit + f1 3
knit + f2 3
knit + f3 3
knit + f4 3
knit + f5 3
knit + f6 3
knit + f7 3
knit + f8 3
knit + f9 3
releasehook 3
knit - f9 3
knit - f8 3
knit - f7 3
knit - f6 3
knit - f5 3
knit - f4 3
knit - f3 3
knit - f2 3
knit - f1 3
knit + f1 3
knit + f2 3
knit + f3 3
knit + f4 3
knit + f5 3
knit + f6 3
knit + f7 3
knit + f8 3
knit + f9 3
xfer f1 b1
xfer f2 b2
xfer f3 b3
xfer f4 b4
xfer f5 b5
xfer f6 b6
xfer f7 b7
xfer f8 b8
rack 1
xfer b1 f2
xfer b2 f3
xfer b3 f4
xfer b4 f5
xfer b5 f6
xfer b6 f7
xfer b7 f8
xfer b8 f9
rack 0
knit - f9 3
knit - f8 3
knit - f7 3
knit - f6 3
knit - f5 3
knit - f4 3
knit - f3 3
knit - f2 3
rack -1
rack 0
knit + f2 3
knit + f3 3
knit + f4 3
knit + f5 3
knit + f6 3
knit + f7 3
knit + f8 3
xfer f2 b2
xfer f3 b3
xfer f4 b4
xfer f5 b5
xfer f6 b6
xfer f7 b7
xfer f8 b8
rack 1
xfer b2 f3
xfer b3 f4
xfer b4 f5
xfer b5 f6
xfer b6 f7
xfer b7 f8
xfer b8 f9
rack 0
knit - f8 3
knit - f7 3
knit - f6 3
knit - f5 3
knit - f4 3
knit - f3 3
rack -1
rack 0
knit + f3 3
knit + f4 3
knit + f5 3
knit + f6 3
knit + f7 3
xfer f3 b3
xfer f4 b4
xfer f5 b5
xfer f6 b6
xfer f7 b7
xfer f8 b8
rack 1
xfer b3 f4
xfer b4 f5
xfer b5 f6
xfer b6 f7
xfer b7 f8
xfer b8 f9
rack 0
knit - f7 3
knit - f6 3
knit - f5 3
knit - f4 3
rack -1
rack 0
knit + f4 3
knit + f5 3
knit + f6 3
xfer f4 b4
xfer f5 b5
xfer f6 b6
xfer f7 b7
xfer f8 b8
rack 1
xfer b4 f5
xfer b5 f6
xfer b6 f7
xfer b7 f8
xfer b8 f9
rack 0
knit - f6 3
knit - f5 3
rack -1
rack 0
knit + f5 3
xfer f5 b5
xfer f6 b6
xfer f7 b7
xfer f8 b8
rack 1
xfer b5 f6
xfer b6 f7
xfer b7 f8
xfer b8 f9
rack 0
rack -1
rack 0
outhook 3
