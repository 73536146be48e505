;!knitout-2
;;Machine: SWGN2
;;Carriers: 1 2 3 4 5 6 7 8 9 10
inhook 3
x-stitch-number 101
rack -0.75
tuck - f8 3
tuck - b8 3
tuck - f7 3
tuck - b7 3
tuck - f6 3
tuck - b6 3
tuck - f5 3
tuck - b5 3
tuck - f4 3
tuck - b4 3
rack 0
x-stitch-number 105
knit + f4 3
knit + f5 3
knit + f6 3
knit + f7 3
knit + f8 3
releasehook 3
knit - b8 3
knit - b7 3
knit - b6 3
knit - b5 3
knit - b4 3
miss - b3 3
xfer f4 bs4
xfer f5 bs5
xfer f6 bs6
xfer f7 bs7
xfer f8 bs8
rack -1
xfer bs4 f3
xfer bs5 f4
xfer bs6 f5
xfer bs7 f6
xfer bs8 f7
rack 0
knit + f3 3
knit + f4 3
knit + f5 3
knit + f6 3
knit + f7 3
tuck + f8 3
xfer b4 fs4
xfer b5 fs5
xfer b6 fs6
xfer b7 fs7
xfer b8 fs8
rack 1
xfer fs4 b3
xfer fs5 b4
xfer fs6 b5
xfer fs7 b6
xfer fs8 b7
rack 0
knit - b7 3
knit - b6 3
knit - b5 3
knit - b4 3
knit - b3 3
miss - b2 3
xfer f3 bs3
xfer f4 bs4
xfer f5 bs5
xfer f6 bs6
xfer f7 bs7
rack -1
xfer bs3 f2
xfer bs4 f3
xfer bs5 f4
xfer bs6 f5
xfer bs7 f6
rack 0
knit + f2 3
knit + f3 3
knit + f4 3
knit + f5 3
knit + f6 3
tuck + f7 3
xfer b3 fs3
xfer b4 fs4
xfer b5 fs5
xfer b6 fs6
xfer b7 fs7
rack 1
xfer fs3 b2
xfer fs4 b3
xfer fs5 b4
xfer fs6 b5
xfer fs7 b6
rack 0
knit - b6 3
knit - b5 3
knit - b4 3
knit - b3 3
knit - b2 3
miss - b1 3
xfer f2 bs2
xfer f3 bs3
xfer f4 bs4
xfer f5 bs5
xfer f6 bs6
rack -1
xfer bs2 f1
xfer bs3 f2
xfer bs4 f3
xfer bs5 f4
xfer bs6 f5
rack 0
knit + f1 3
knit + f2 3
knit + f3 3
knit + f4 3
knit + f5 3
tuck + f6 3
xfer b2 fs2
xfer b3 fs3
xfer b4 fs4
xfer b5 fs5
xfer b6 fs6
rack 1
xfer fs2 b1
xfer fs3 b2
xfer fs4 b3
xfer fs5 b4
xfer fs6 b5
rack 0
knit - b5 3
knit - b4 3
knit - b3 3
knit - b2 3
knit - b1 3
miss - b0 3
xfer f1 bs1
xfer f2 bs2
xfer f3 bs3
xfer f4 bs4
xfer f5 bs5
rack -1
xfer bs1 f0
xfer bs2 f1
xfer bs3 f2
xfer bs4 f3
xfer bs5 f4
rack 0
knit + f0 3
knit + f1 3
knit + f2 3
knit + f3 3
knit + f4 3
tuck + f5 3
xfer b1 fs1
xfer b2 fs2
xfer b3 fs3
xfer b4 fs4
xfer b5 fs5
rack 1
xfer fs1 b0
xfer fs2 b1
xfer fs3 b2
xfer fs4 b3
xfer fs5 b4
rack 0
knit - b4 3
knit - b3 3
knit - b2 3
knit - b1 3
knit - b0 3
miss - b-1 3
xfer f0 bs0
xfer f1 bs1
xfer f2 bs2
xfer f3 bs3
xfer f4 bs4
rack -1
xfer bs0 f-1
xfer bs1 f0
xfer bs2 f1
xfer bs3 f2
xfer bs4 f3
rack 0
knit + f-1 3
knit + f0 3
knit + f1 3
knit + f2 3
knit + f3 3
tuck + f4 3
xfer b0 fs0
xfer b1 fs1
xfer b2 fs2
xfer b3 fs3
xfer b4 fs4
rack 1
xfer fs0 b-1
xfer fs1 b0
xfer fs2 b1
xfer fs3 b2
xfer fs4 b3
rack 0
knit - b3 3
knit - b2 3
knit - b1 3
knit - b0 3
knit - b-1 3
miss - b-2 3
xfer f-1 bs-1
xfer f0 bs0
xfer f1 bs1
xfer f2 bs2
xfer f3 bs3
rack -1
xfer bs-1 f-2
xfer bs0 f-1
xfer bs1 f0
xfer bs2 f1
xfer bs3 f2
rack 0
knit + f-2 3
knit + f-1 3
knit + f0 3
knit + f1 3
knit + f2 3
tuck + f3 3
xfer b-1 fs-1
xfer b0 fs0
xfer b1 fs1
xfer b2 fs2
xfer b3 fs3
rack 1
xfer fs-1 b-2
xfer fs0 b-1
xfer fs1 b0
xfer fs2 b1
xfer fs3 b2
rack 0
knit - b2 3
knit - b1 3
knit - b0 3
knit - b-1 3
knit - b-2 3
miss - b-3 3
xfer f-2 bs-2
xfer f-1 bs-1
xfer f0 bs0
xfer f1 bs1
xfer f2 bs2
rack -1
xfer bs-2 f-3
xfer bs-1 f-2
xfer bs0 f-1
xfer bs1 f0
xfer bs2 f1
rack 0
knit + f-3 3
knit + f-2 3
knit + f-1 3
knit + f0 3
knit + f1 3
tuck + f2 3
xfer b-2 fs-2
xfer b-1 fs-1
xfer b0 fs0
xfer b1 fs1
xfer b2 fs2
rack 1
xfer fs-2 b-3
xfer fs-1 b-2
xfer fs0 b-1
xfer fs1 b0
xfer fs2 b1
rack 0
knit - b1 3
knit - b0 3
knit - b-1 3
knit - b-2 3
knit - b-3 3
miss - b-4 3
xfer f-3 bs-3
xfer f-2 bs-2
xfer f-1 bs-1
xfer f0 bs0
xfer f1 bs1
rack -1
xfer bs-3 f-4
xfer bs-2 f-3
xfer bs-1 f-2
xfer bs0 f-1
xfer bs1 f0
rack 0
knit + f-4 3
knit + f-3 3
knit + f-2 3
knit + f-1 3
knit + f0 3
tuck + f1 3
xfer b-3 fs-3
xfer b-2 fs-2
xfer b-1 fs-1
xfer b0 fs0
xfer b1 fs1
rack 1
xfer fs-3 b-4
xfer fs-2 b-3
xfer fs-1 b-2
xfer fs0 b-1
xfer fs1 b0
rack 0
knit - b0 3
knit - b-1 3
knit - b-2 3
knit - b-3 3
knit - b-4 3
xfer b-4 f-4
knit + f-4 3
rack -1
xfer f-4 b-3
knit + b-3 3
rack 0
xfer b-3 f-3
knit + f-3 3
rack -1
xfer f-3 b-2
knit + b-2 3
rack 0
xfer b-2 f-2
knit + f-2 3
rack -1
xfer f-2 b-1
knit + b-1 3
rack 0
xfer b-1 f-1
knit + f-1 3
rack -1
xfer f-1 b0
knit + b0 3
rack 0
xfer b0 f0
knit + f0 3
rack -1
xfer f0 b1
knit + b1 3
rack 0
xfer b1 f1
knit + f1 3
knit + f2 3
knit + f3 3
knit + f4 3
knit + f5 3
knit + f6 3
knit + f7 3
knit + f8 3
x-stitch-number 106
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
outhook 3
drop f8
drop f7
drop f6
drop f5
drop f4
drop f3
drop f2
drop f1
