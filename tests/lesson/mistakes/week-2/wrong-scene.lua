-- wrong-scene.lua — a scene's path written as if from the course's top folder, not from this lesson's.
title { en = "Wrong path", pt = "Caminho errado" }
scene "scenes/lecture-16x12.scene"
