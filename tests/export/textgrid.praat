# textgrid.praat - read a TextGrid with Praat itself and print what it holds:
# per tier its name and interval count, per interval start, end and label.
# Fails (exit 1) if an interval does not start where the previous one ended
# or a tier does not span the TextGrid.
#   praat --run textgrid.praat FILE
form Read a TextGrid
	sentence file
endform
grid = Read from file: file$
xmin = Get start time
xmax = Get end time
tiers = Get number of tiers
appendInfoLine: "TextGrid ", fixed$(xmin, 4), " ", fixed$(xmax, 4), " tiers=", tiers
for tier to tiers
	name$ = Get tier name: tier
	intervals = Get number of intervals: tier
	appendInfoLine: "tier ", name$, " intervals=", intervals
	previous = xmin
	for i to intervals
		t0 = Get start time of interval: tier, i
		t1 = Get end time of interval: tier, i
		label$ = Get label of interval: tier, i
		if t0 <> previous
			exitScript: "tier ", name$, " interval ", i, " starts at ", t0, ", not at ", previous
		endif
		previous = t1
		appendInfoLine: fixed$(t0, 4), " ", fixed$(t1, 4), " ", label$
	endfor
	if previous <> xmax
		exitScript: "tier ", name$, " ends at ", previous, ", not at ", xmax
	endif
endfor
