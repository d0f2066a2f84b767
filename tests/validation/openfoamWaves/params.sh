# Sourced: per tutorial the still-water level (the setFieldsDict box top, m), the wave height H (waveProperties,
# m) and the start of the comparison window (s: the ramp over and the waves past every gauge).
case $tutorial in
    stokesI) level=0.6 H=0.05 from=8 ;;
    stokesII) level=0.4 H=0.05 from=10 ;;
    stokesV) level=0.4 H=0.1 from=12 ;;
    *) echo "unknown tutorial $tutorial (stokesI, stokesII, stokesV)" >&2; exit 1 ;;
esac
