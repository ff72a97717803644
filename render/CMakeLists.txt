# Off-screen rendering (OSMesa) arrives with the rendering work; nothing is built yet.
