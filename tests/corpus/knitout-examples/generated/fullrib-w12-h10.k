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
;-----------------------------------
rack +0.25
knit + f1 1
knit + b1 1
knit + f2 1
knit + b2 1
knit + f3 1
knit + b3 1
knit + f4 1
knit + b4 1
knit + f5 1
knit + b5 1
knit + f6 1
knit + b6 1
knit + f7 1
knit + b7 1
knit + f8 1
knit + b8 1
knit + f9 1
knit + b9 1
knit + f10 1
knit + b10 1
knit + f11 1
knit + b11 1
knit + f12 1
knit - f12 1
knit - b11 1
knit - f11 1
knit - b10 1
knit - f10 1
knit - b9 1
knit - f9 1
knit - b8 1
knit - f8 1
knit - b7 1
knit - f7 1
knit - b6 1
knit - f6 1
knit - b5 1
knit - f5 1
knit - b4 1
knit - f4 1
knit - b3 1
knit - f3 1
knit - b2 1
knit - f2 1
knit - b1 1
knit - f1 1
knit + f1 1
knit + b1 1
knit + f2 1
knit + b2 1
knit + f3 1
knit + b3 1
knit + f4 1
knit + b4 1
knit + f5 1
knit + b5 1
knit + f6 1
knit + b6 1
knit + f7 1
knit + b7 1
knit + f8 1
knit + b8 1
knit + f9 1
knit + b9 1
knit + f10 1
knit + b10 1
knit + f11 1
knit + b11 1
knit + f12 1
knit - f12 1
knit - b11 1
knit - f11 1
knit - b10 1
knit - f10 1
knit - b9 1
knit - f9 1
knit - b8 1
knit - f8 1
knit - b7 1
knit - f7 1
knit - b6 1
knit - f6 1
knit - b5 1
knit - f5 1
knit - b4 1
knit - f4 1
knit - b3 1
knit - f3 1
knit - b2 1
knit - f2 1
knit - b1 1
knit - f1 1
knit + f1 1
knit + b1 1
knit + f2 1
knit + b2 1
knit + f3 1
knit + b3 1
knit + f4 1
knit + b4 1
knit + f5 1
knit + b5 1
knit + f6 1
knit + b6 1
knit + f7 1
knit + b7 1
knit + f8 1
knit + b8 1
knit + f9 1
knit + b9 1
knit + f10 1
knit + b10 1
knit + f11 1
knit + b11 1
knit + f12 1
knit - f12 1
knit - b11 1
knit - f11 1
knit - b10 1
knit - f10 1
knit - b9 1
knit - f9 1
knit - b8 1
knit - f8 1
knit - b7 1
knit - f7 1
knit - b6 1
knit - f6 1
knit - b5 1
knit - f5 1
knit - b4 1
knit - f4 1
knit - b3 1
knit - f3 1
knit - b2 1
knit - f2 1
knit - b1 1
knit - f1 1
knit + f1 1
knit + b1 1
knit + f2 1
knit + b2 1
knit + f3 1
knit + b3 1
knit + f4 1
knit + b4 1
knit + f5 1
knit + b5 1
knit + f6 1
knit + b6 1
knit + f7 1
knit + b7 1
knit + f8 1
knit + b8 1
knit + f9 1
knit + b9 1
knit + f10 1
knit + b10 1
knit + f11 1
knit + b11 1
knit + f12 1
knit - f12 1
knit - b11 1
knit - f11 1
knit - b10 1
knit - f10 1
knit - b9 1
knit - f9 1
knit - b8 1
knit - f8 1
knit - b7 1
knit - f7 1
knit - b6 1
knit - f6 1
knit - b5 1
knit - f5 1
knit - b4 1
knit - f4 1
knit - b3 1
knit - f3 1
knit - b2 1
knit - f2 1
knit - b1 1
knit - f1 1
knit + f1 1
knit + b1 1
knit + f2 1
knit + b2 1
knit + f3 1
knit + b3 1
knit + f4 1
knit + b4 1
knit + f5 1
knit + b5 1
knit + f6 1
knit + b6 1
knit + f7 1
knit + b7 1
knit + f8 1
knit + b8 1
knit + f9 1
knit + b9 1
knit + f10 1
knit + b10 1
knit + f11 1
knit + b11 1
knit + f12 1
knit - f12 1
knit - b11 1
knit - f11 1
knit - b10 1
knit - f10 1
knit - b9 1
knit - f9 1
knit - b8 1
knit - f8 1
knit - b7 1
knit - f7 1
knit - b6 1
knit - f6 1
knit - b5 1
knit - f5 1
knit - b4 1
knit - f4 1
knit - b3 1
knit - f3 1
knit - b2 1
knit - f2 1
knit - b1 1
knit - f1 1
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
drop b1
drop b2
drop b3
drop b4
drop b5
drop b6
drop b7
drop b8
drop b9
drop b10
drop b11
drop b12
rack 0
