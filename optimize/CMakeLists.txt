# optimize/: NLopt sizing of gears (issue 5). Not built yet.
