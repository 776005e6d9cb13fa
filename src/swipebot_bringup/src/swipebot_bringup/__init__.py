"""SwipeBot bringup: process supervision, run recording and evaluation."""
