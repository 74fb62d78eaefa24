"""Segmentation of a motion into the evaluation unit: 10 s clips (500 control steps at 50 Hz)."""

from __future__ import annotations

from dataclasses import dataclass

CLIP_LENGTH_S = 10.0


@dataclass(frozen=True)
class Clip:
    index: int
    start_frame: int
    stop_frame: int  # exclusive

    @property
    def num_frames(self) -> int:
        return self.stop_frame - self.start_frame


def segment_clips(num_frames: int, fps: float, clip_length_s: float = CLIP_LENGTH_S, min_tail_s: float = 1.0) -> list[Clip]:
    """Consecutive non-overlapping clips of `clip_length_s`.

    A motion shorter than one clip is one clip (the appendix evaluates it unsegmented); a tail
    shorter than `min_tail_s` after the last full clip is dropped, a longer one is its own clip.
    """
    if num_frames <= 0:
        return []
    per_clip = round(clip_length_s * fps)
    if num_frames <= per_clip:
        return [Clip(0, 0, num_frames)]
    clips = [Clip(i, i * per_clip, (i + 1) * per_clip) for i in range(num_frames // per_clip)]
    tail = num_frames - clips[-1].stop_frame
    if tail >= min_tail_s * fps:
        clips.append(Clip(len(clips), clips[-1].stop_frame, num_frames))
    return clips
