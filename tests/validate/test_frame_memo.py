"""The parametric items' selection memo: a hit needs the same frame object and key."""

import pandas as pd

from validate.cases.parametric.rows import FrameMemo


def test_a_selection_is_reused_for_the_same_frame_only():
    memo, calls = FrameMemo(size=2), []
    a = pd.DataFrame({"x": [1.0, 2.0]})
    b = a.copy()  # equal content, another frame

    def make(frame):
        calls.append(frame)
        return frame[frame["x"] > 1]

    first = memo.get(a, "gt1", lambda: make(a))
    assert memo.get(a, "gt1", lambda: make(a)) is first
    assert memo.get(b, "gt1", lambda: make(b)) is not first
    assert memo.get(a, "other", lambda: make(a)) is not first
    assert len(calls) == 3
    memo.get(a, "gt1", lambda: make(a))  # dropped: the two newer entries filled the memo
    assert len(calls) == 4
