// After the step's last temperature solution has passed checkTemperature.H:
// a diverged step is not recorded.
peakTemperature = max(peakTemperature, T);
